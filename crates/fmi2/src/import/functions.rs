//! The FMU binary's entry points as a struct of typed function pointers, resolved once at load time.

use crate::sys;
use libloading::os::unix::Library;

macro_rules! functions {
    ($($field:ident: $ty:ident = $name:literal,)*) => {
        /// Every FMI 2.0 Co-Simulation function of one binary ([`sys::CO_SIMULATION_FUNCTIONS`]).
        ///
        /// The pointers are valid while the [`Library`] they came from is loaded; the owner of this struct
        /// keeps that library alive for as long as it (and every instance made from it) lives.
        #[derive(Clone, Copy)]
        // All are resolved, as a binary lacking any is not an FMI 2.0 CS FMU, though the importer does not
        // call every one (directional and input derivatives, asynchronous steps).
        #[allow(dead_code)]
        pub(crate) struct Functions {
            $(pub(crate) $field: sys::$ty,)*
        }

        impl Functions {
            /// The names, in the order of the fields, for checking against `sys::CO_SIMULATION_FUNCTIONS`.
            #[cfg(test)]
            pub(crate) const NAMES: &'static [&'static str] = &[$($name,)*];

            /// Resolves every function, or names all that are missing.
            ///
            /// # Safety
            /// `library` is an FMI 2.0 binary: each symbol found under a standard name has the standard's
            /// signature (the types of `sys`). Nothing can check that; it is the FMU's promise.
            pub(crate) unsafe fn load(library: &Library) -> Result<Self, Vec<String>> {
                let mut missing = Vec::new();
                $(
                    // SAFETY: the type is the standard's for this name (this function's contract); the
                    // copied pointer is used only while `library` stays loaded (the struct's contract).
                    let $field = match unsafe { library.get::<sys::$ty>(concat!($name, "\0").as_bytes()) } {
                        Ok(symbol) => Some(*symbol),
                        Err(_) => {
                            missing.push($name.to_owned());
                            None
                        }
                    };
                )*
                match ($($field,)*) {
                    ($(Some($field),)*) => Ok(Self { $($field,)* }),
                    _ => Err(missing),
                }
            }
        }
    };
}

functions! {
    get_types_platform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2TerminateTYPE = "fmi2Terminate",
    reset: fmi2ResetTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    get_string: fmi2GetStringTYPE = "fmi2GetString",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    set_string: fmi2SetStringTYPE = "fmi2SetString",
    get_fmu_state: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_fmu_state: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_fmu_state: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    cancel_step: fmi2CancelStepTYPE = "fmi2CancelStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_integer_status: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    get_boolean_status: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    get_string_status: fmi2GetStringStatusTYPE = "fmi2GetStringStatus",
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_the_standard_list() {
        assert_eq!(Functions::NAMES, &sys::CO_SIMULATION_FUNCTIONS[..]);
    }
}
