//! The shared library of an FMU: loaded with `libloading`, its `fmi2*` functions looked up once
//! into a table of function pointers typed by [`crate::fmi2::abi`].

use std::path::{Path, PathBuf};

use libloading::Library;

use crate::fmi2::abi::*;

/// How to load an FMU's binary.
#[derive(Clone, Debug, Default)]
pub struct LoadOptions {
    /// Load the FMU's library with `RTLD_GLOBAL` (its symbols become visible to libraries it
    /// loads later).
    pub global: bool,
    /// Libraries to load with `RTLD_GLOBAL` before the FMU's, kept loaded as long as the FMU:
    /// e.g. `libpython3.11.so` for pythonfmu's FMUs, whose binary uses CPython symbols without
    /// linking libpython.
    pub preload: Vec<PathBuf>,
}

/// Folder name of this platform's binaries in an FMU (`binaries/<platform>/`).
pub const PLATFORM: &str = if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
    "linux64"
} else if cfg!(target_os = "linux") {
    "linux32"
} else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
    "win64"
} else if cfg!(target_os = "macos") {
    "darwin64"
} else {
    "unknown"
};

/// File extension of shared libraries here.
pub const LIBRARY_EXTENSION: &str = if cfg!(target_os = "windows") {
    "dll"
} else if cfg!(target_os = "macos") {
    "dylib"
} else {
    "so"
};

macro_rules! functions {
    ($( $field:ident : $ty:ty = $symbol:literal ),* $(,)?) => {
        /// Every FMI 2.0 function of one FMU binary; `None` where the binary lacks the symbol.
        #[allow(missing_docs)]
        #[derive(Clone, Copy)]
        pub struct Functions {
            $( pub $field: Option<$ty>, )*
        }

        impl Functions {
            /// Looks every function up in `lib`.
            fn load(lib: &Library) -> Self {
                // SAFETY: each symbol is read with the function type the standard gives it.
                unsafe {
                    Self { $( $field: lib.get::<$ty>(concat!($symbol, "\0").as_bytes()).ok().map(|s| *s), )* }
                }
            }

            /// Names of the functions in `names` the binary does not have.
            pub fn missing(&self, names: &[&str]) -> Vec<String> {
                let mut out = Vec::new();
                $( if self.$field.is_none() && names.contains(&$symbol) { out.push($symbol.to_string()); } )*
                out
            }
        }
    };
}

functions! {
    get_types_platform: fmi2GetStringTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetStringTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2ComponentTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ComponentTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2ComponentTYPE = "fmi2Terminate",
    reset: fmi2ComponentTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetIntegerTYPE = "fmi2GetBoolean",
    get_string: fmi2GetStringsTYPE = "fmi2GetString",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetIntegerTYPE = "fmi2SetBoolean",
    set_string: fmi2SetStringTYPE = "fmi2SetString",
    get_fmu_state: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_fmu_state: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_fmu_state: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    enter_event_mode: fmi2ComponentTYPE = "fmi2EnterEventMode",
    new_discrete_states: fmi2NewDiscreteStatesTYPE = "fmi2NewDiscreteStates",
    enter_continuous_time_mode: fmi2ComponentTYPE = "fmi2EnterContinuousTimeMode",
    completed_integrator_step: fmi2CompletedIntegratorStepTYPE = "fmi2CompletedIntegratorStep",
    set_time: fmi2SetTimeTYPE = "fmi2SetTime",
    set_continuous_states: fmi2SetContinuousStatesTYPE = "fmi2SetContinuousStates",
    get_derivatives: fmi2GetRealArrayTYPE = "fmi2GetDerivatives",
    get_event_indicators: fmi2GetRealArrayTYPE = "fmi2GetEventIndicators",
    get_continuous_states: fmi2GetRealArrayTYPE = "fmi2GetContinuousStates",
    get_nominals_of_continuous_states: fmi2GetRealArrayTYPE = "fmi2GetNominalsOfContinuousStates",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    cancel_step: fmi2ComponentTYPE = "fmi2CancelStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_integer_status: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    get_boolean_status: fmi2GetIntegerStatusTYPE = "fmi2GetBooleanStatus",
}

/// Functions every FMI 2.0 binary has, whatever its interface type.
pub const COMMON_FUNCTIONS: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
];
/// Functions a Co-Simulation binary must have besides [`COMMON_FUNCTIONS`].
pub const CS_FUNCTIONS: &[&str] = &["fmi2DoStep"];
/// Functions a Model Exchange binary must have besides [`COMMON_FUNCTIONS`].
pub const ME_FUNCTIONS: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
];

/// Opens a shared library, resolving every symbol now; `global` makes its symbols visible to
/// libraries loaded later (`RTLD_GLOBAL`; Windows has no such scope and ignores it).
///
/// # Safety
/// Loading a library runs its initialisers.
#[cfg(unix)]
unsafe fn open(path: &Path, global: bool) -> Result<Library, libloading::Error> {
    use libloading::os::unix::{Library as UnixLibrary, RTLD_GLOBAL, RTLD_LOCAL, RTLD_NOW};
    let scope = if global { RTLD_GLOBAL } else { RTLD_LOCAL };
    // SAFETY: the caller's.
    unsafe { UnixLibrary::open(Some(path), RTLD_NOW | scope) }.map(Into::into)
}

/// Opens a shared library (see the unix variant).
///
/// # Safety
/// Loading a library runs its initialisers.
#[cfg(not(unix))]
unsafe fn open(path: &Path, _global: bool) -> Result<Library, libloading::Error> {
    // SAFETY: the caller's.
    unsafe { Library::new(path) }
}

/// A loaded FMU binary with its function table. The libraries stay loaded while it lives.
pub struct Binary {
    /// Path of the shared library.
    pub path: PathBuf,
    /// The functions.
    pub functions: Functions,
    _library: Library,
    _preloaded: Vec<Library>,
}

impl Binary {
    /// Loads `path` as `options` say and checks it has the `required` functions.
    pub fn load(path: &Path, options: &LoadOptions, required: &[&str]) -> Result<Self, String> {
        let mut preloaded = Vec::new();
        for p in &options.preload {
            // SAFETY: loading a library runs its initialisers; the user named it.
            let lib = unsafe { open(p, true) }
                .map_err(|e| format!("cannot preload {}: {e}", p.display()))?;
            preloaded.push(lib);
        }
        // SAFETY: as above; the FMU's binary is what the user asked to load.
        let library = unsafe { open(path, options.global) }.map_err(|e| {
            format!(
                "cannot load {}: {e}{}",
                path.display(),
                if e.to_string().contains("undefined symbol: Py") {
                    " (the FMU needs libpython: preload it, e.g. --preload \
                     \"$(python3 -c 'import sysconfig; print(sysconfig.get_config_var(\"LIBDIR\"))')/libpython3.11.so\")"
                } else {
                    ""
                }
            )
        })?;
        let functions = Functions::load(&library);
        let missing = functions.missing(required);
        if !missing.is_empty() {
            return Err(format!(
                "{} lacks the FMI 2.0 functions {}",
                path.display(),
                missing.join(", ")
            ));
        }
        Ok(Self {
            path: path.to_path_buf(),
            functions,
            _library: library,
            _preloaded: preloaded,
        })
    }
}
