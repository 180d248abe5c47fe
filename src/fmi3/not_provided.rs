#![allow(non_snake_case)]
//! The exported FMI 3.0 functions that this Co-Simulation FMU does not provide: Model Exchange,
//! Scheduled Execution, clocks, event mode, derivatives and variable dependencies. Each answers
//! fmi3Error and logs why (`super::exports` checks their types against the official header).

use fmi_sys::fmi3::{
    fmi3Boolean, fmi3Clock, fmi3DependencyKind, fmi3Float64, fmi3Instance, fmi3Int32, fmi3IntervalQualifier,
    fmi3Status, fmi3UInt64, fmi3ValueReference,
};

use super::guard as g;

/// The functions of FMI 3.0 that this Co-Simulation FMU does not provide (Model Exchange,
/// Scheduled Execution, clocks, event mode, derivatives): each answers fmi3Error and logs why,
/// through the instance's own checks (a NULL or foreign instance is refused first).
macro_rules! not_provided {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) => $why:literal;)*) => {$(
        #[doc = concat!("Not provided: answers fmi3Error (", $why, ").")]
        ///
        /// # Safety
        /// FMI 3.0 contract.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            let _ = ($($arg,)*);
            unsafe { g::not_applicable(instance, stringify!($name), $why) }
        }
    )*};
}

not_provided! {
    fmi3GetClock(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Clock,
    ) => "the FMU has no clocks (basic Co-Simulation)";
    fmi3SetClock(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Clock,
    ) => "the FMU has no clocks (basic Co-Simulation)";
    fmi3GetNumberOfVariableDependencies(
        valueReference: fmi3ValueReference,
        nDependencies: *mut usize,
    ) => "variable dependencies are given in modelDescription.xml only";
    fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize,
        dependencyKinds: *mut fmi3DependencyKind,
        nDependencies: usize,
    ) => "variable dependencies are given in modelDescription.xml only";
    fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) => "providesDirectionalDerivatives=\"false\"";
    fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) => "providesAdjointDerivatives=\"false\"";
    fmi3GetIntervalDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        intervals: *mut fmi3Float64,
        qualifiers: *mut fmi3IntervalQualifier,
    ) => "the FMU has no clocks";
    fmi3GetIntervalFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier,
    ) => "the FMU has no clocks";
    fmi3GetShiftDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        shifts: *mut fmi3Float64,
    ) => "the FMU has no clocks";
    fmi3GetShiftFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
    ) => "the FMU has no clocks";
    fmi3SetIntervalDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        intervals: *const fmi3Float64,
    ) => "the FMU has no clocks";
    fmi3SetIntervalFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64,
    ) => "the FMU has no clocks";
    fmi3SetShiftDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        shifts: *const fmi3Float64,
    ) => "the FMU has no clocks";
    fmi3SetShiftFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64,
    ) => "the FMU has no clocks";
    fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) => "the FMU has no event mode (hasEventMode=\"false\")";
    fmi3CompletedIntegratorStep(
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3SetContinuousStates(
        continuousStates: *const fmi3Float64,
        nContinuousStates: usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetContinuousStateDerivatives(
        derivatives: *mut fmi3Float64,
        nContinuousStates: usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetEventIndicators(
        eventIndicators: *mut fmi3Float64,
        nEventIndicators: usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetContinuousStates(
        continuousStates: *mut fmi3Float64,
        nContinuousStates: usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetNominalsOfContinuousStates(
        nominals: *mut fmi3Float64,
        nContinuousStates: usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetNumberOfEventIndicators(
        nEventIndicators: *mut usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetNumberOfContinuousStates(
        nContinuousStates: *mut usize,
    ) => "Model Exchange is not implemented (no <ModelExchange>)";
    fmi3GetOutputDerivatives(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        orders: *const fmi3Int32,
        values: *mut fmi3Float64,
        nValues: usize,
    ) => "maxOutputDerivativeOrder=\"0\"";
    fmi3ActivateModelPartition(
        clockReference: fmi3ValueReference,
        activationTime: fmi3Float64,
    ) => "Scheduled Execution is not implemented (no <ScheduledExecution>)";
}
