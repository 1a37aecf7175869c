//! The names of the functions this library exports: the FMI 2.0 common
//! functions, then those of co-simulation (FMI 2.0.x §2.1 and §4.2), each
//! defined in [`super::abi`]. `railfmu inspect` looks for each of them in an
//! FMU's binary.

/// The 34 functions an FMI 2.0 co-simulation binary exports, by C name.
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[cfg(test)]
mod tests {
    /// The list is the set of functions abi.rs exports (read from its
    /// source: each `pub extern "C" fn` or `pub unsafe extern "C" fn`).
    #[test]
    fn the_list_is_what_abi_exports() {
        let source = include_str!("abi.rs");
        let mut exported: Vec<&str> = source
            .lines()
            .filter_map(|l| {
                l.trim_start().strip_prefix("pub extern \"C\" fn ").or_else(|| l.trim_start().strip_prefix("pub unsafe extern \"C\" fn "))
            })
            .map(|rest| rest.split('(').next().unwrap_or(rest))
            .collect();
        exported.sort();
        let mut listed = super::FMI2_CS_FUNCTIONS.to_vec();
        listed.sort();
        assert_eq!(exported, listed);
    }
}
