//! Robot model and workspace.
