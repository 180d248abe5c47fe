//! The library's unload hook: it empties [`crate::fmu::cache`] (the variable tables,
//! modelDescription.xml documents and the parsed built-in URDF computed once per load), so that a
//! master that loads and unloads the FMU repeatedly gets its memory back at each `dlclose`.
//!
//! ELF: a function in `.fini_array`, which the dynamic loader runs when the library is unmapped
//! (and at process exit). Mach-O: `__mod_term_func`, likewise. Windows has no hook here (nothing
//! runs at `FreeLibrary`): there the cache of a DLL that is unloaded stays allocated until the
//! process ends (for the servicer its table, the 0.34 MB modelDescription.xml and the arm), and a
//! DLL loaded again builds a new one.

extern "C" fn unload() {
    // Never unwind into the loader.
    let _ = std::panic::catch_unwind(crate::fmu::cache::clear);
}

#[cfg(all(unix, not(target_vendor = "apple")))]
#[used]
#[link_section = ".fini_array"]
static UNLOAD: extern "C" fn() = unload;

#[cfg(target_vendor = "apple")]
#[used]
#[link_section = "__DATA,__mod_term_func,mod_term_funcs"]
static UNLOAD: extern "C" fn() = unload;
