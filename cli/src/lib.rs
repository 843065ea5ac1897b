//! The FMUs exosim builds, and the `pack` job of the `exosim` command.

#![warn(missing_docs)]

pub mod demo;

use std::path::{Path, PathBuf};
use std::process::Command;

use exosim::pack::{write_fmu, FmuSpec, PlatformBinary};

/// Every FMU of the library: its crate and its model.
pub const FMUS: &[FmuSpec] = &[
    FmuSpec::of::<pid_controller::PidController>("pid_controller"),
    FmuSpec::of::<hydraulic_cylinder::HydraulicCylinder>("hydraulic_cylinder"),
    FmuSpec::of::<pneumatic_motor::PneumaticMotor>("pneumatic_motor"),
    FmuSpec::of::<human_body::HumanBody>("human_body"),
];

/// The workspace root (where `Cargo.toml`, `modelDescription/` and `dist/` are).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("cli/ sits in the workspace")
        .to_path_buf()
}

/// Finds an FMU by model or crate name.
pub fn find(name: &str) -> Option<&'static FmuSpec> {
    FMUS.iter()
        .find(|s| s.model_name == name || s.crate_name == name)
}

/// A platform the FMUs carry a binary for, by its FMI 2.0 folder name under `binaries/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    /// `linux64`: x86-64 Linux (glibc), built natively.
    Linux64,
    /// `win64`: x86-64 Windows, cross-built with mingw-w64 (`x86_64-pc-windows-gnu`).
    Win64,
}

impl Platform {
    /// Every platform `exosim pack` can build.
    pub const ALL: [Platform; 2] = [Platform::Linux64, Platform::Win64];
    /// What `exosim pack` builds when `--platforms` is not given.
    pub const DEFAULT: [Platform; 2] = [Platform::Linux64, Platform::Win64];

    /// The folder name under `binaries/`.
    pub fn name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
        }
    }

    /// Parses a folder name (`linux64`, `win64`).
    pub fn parse(name: &str) -> Result<Self, String> {
        let name = name.trim();
        let known: Vec<_> = Self::ALL.iter().map(|p| p.name()).collect();
        if name == "darwin64" {
            return Err(format!(
                "darwin64 (macOS) binaries are not built yet (available: {})",
                known.join(", ")
            ));
        }
        Self::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| format!("unknown platform \"{name}\" (known: {})", known.join(", ")))
    }

    /// The comma-separated list of [`Platform::DEFAULT`].
    pub fn default_list() -> String {
        let names: Vec<_> = Self::DEFAULT.iter().map(|p| p.name()).collect();
        names.join(",")
    }

    /// Parses a comma-separated list, e.g. `linux64,win64`.
    pub fn parse_list(list: &str) -> Result<Vec<Self>, String> {
        let mut platforms = Vec::new();
        for name in list.split(',').filter(|n| !n.trim().is_empty()) {
            let p = Self::parse(name)?;
            if !platforms.contains(&p) {
                platforms.push(p);
            }
        }
        if platforms.is_empty() {
            return Err("--platforms names no platform".into());
        }
        Ok(platforms)
    }

    /// The Rust target triple; `None` for the native build.
    fn rust_target(self) -> Option<&'static str> {
        match self {
            Platform::Linux64 => None,
            Platform::Win64 => Some("x86_64-pc-windows-gnu"),
        }
    }

    /// The extension of a shared library there.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
        }
    }

    /// The file cargo leaves for crate `crate_name`.
    fn library_file(self, crate_name: &str) -> String {
        match self {
            Platform::Linux64 => format!("lib{crate_name}.so"),
            Platform::Win64 => format!("{crate_name}.dll"),
        }
    }

    /// Checks that the tools to build for this platform are installed; the error names the
    /// command that installs them.
    pub fn check_toolchain(self) -> Result<(), String> {
        match self {
            Platform::Linux64 => {
                if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
                    Ok(())
                } else {
                    Err("linux64 binaries are built on x86-64 Linux only".into())
                }
            }
            Platform::Win64 => {
                let target = "x86_64-pc-windows-gnu";
                let hint = "or pack without Windows binaries: exosim pack --platforms linux64";
                let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
                let libdir = Command::new(&rustc)
                    .args(["--print", "target-libdir", "--target", target])
                    .output()
                    .ok()
                    .filter(|o| o.status.success())
                    .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
                let has_std =
                    libdir
                        .and_then(|d| std::fs::read_dir(d).ok())
                        .is_some_and(|mut d| {
                            d.any(|e| {
                                e.is_ok_and(|e| {
                                    e.file_name().to_string_lossy().starts_with("libstd-")
                                })
                            })
                        });
                if !has_std {
                    return Err(format!(
                        "win64: the Rust standard library for {target} is not installed; \
                         install it with `rustup target add {target}` (or `bash ci/toolchains.sh`; \
                         {hint})"
                    ));
                }
                let linker = Command::new(WIN64_LINKER).arg("--version").output();
                if !linker.is_ok_and(|o| o.status.success()) {
                    return Err(format!(
                        "win64: the mingw-w64 linker {WIN64_LINKER} is not installed; install it \
                         with `apt-get install gcc-mingw-w64-x86-64` (or `bash ci/toolchains.sh`; \
                         {hint})"
                    ));
                }
                Ok(())
            }
        }
    }
}

/// The linker of the `win64` build (also named in `.cargo/config.toml`).
const WIN64_LINKER: &str = "x86_64-w64-mingw32-gcc";

/// Builds the cdylibs of `specs` for `platform` in release mode with their `fmu` feature (one
/// cargo call) and returns their paths.
pub fn build_libraries(specs: &[&FmuSpec], platform: Platform) -> Result<Vec<PathBuf>, String> {
    platform.check_toolchain()?;
    build_checked(specs, platform)
}

/// [`build_libraries`] once the toolchain is checked.
fn build_checked(specs: &[&FmuSpec], platform: Platform) -> Result<Vec<PathBuf>, String> {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(&root).args(["build", "--release", "--lib"]);
    if let Some(target) = platform.rust_target() {
        cmd.args(["--target", target]);
        if platform == Platform::Win64 {
            // The standard library's symbols and debug information would make each DLL 6 MB.
            cmd.env("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", WIN64_LINKER)
                .env("CARGO_PROFILE_RELEASE_STRIP", "symbols");
        }
    }
    let features: Vec<String> = specs
        .iter()
        .map(|s| format!("{}/fmu", s.crate_name))
        .collect();
    for s in specs {
        cmd.args(["-p", s.crate_name]);
    }
    cmd.args(["--features", &features.join(",")]);
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!(
            "building the FMU libraries for {} failed ({status})",
            platform.name()
        ));
    }
    let mut dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    if let Some(target) = platform.rust_target() {
        dir.push(target);
    }
    dir.push("release");
    specs
        .iter()
        .map(|s| {
            let lib = dir.join(platform.library_file(s.crate_name));
            if lib.exists() {
                Ok(lib)
            } else {
                Err(format!("the build left no {}", lib.display()))
            }
        })
        .collect()
}

/// Builds `specs` for every one of `platforms` and writes `<out_dir>/<Model>.fmu` for each (one
/// binary per platform). Every platform's toolchain is checked before anything is built.
/// Returns the FMU paths.
pub fn package(
    specs: &[&FmuSpec],
    out_dir: &Path,
    platforms: &[Platform],
) -> Result<Vec<PathBuf>, String> {
    for p in platforms {
        p.check_toolchain()?;
    }
    let mut binaries: Vec<Vec<PlatformBinary>> = vec![Vec::new(); specs.len()];
    for &platform in platforms {
        let libs = build_checked(specs, platform)?;
        for (path, per_fmu) in libs.into_iter().zip(&mut binaries) {
            per_fmu.push(PlatformBinary {
                platform: platform.name(),
                extension: platform.extension(),
                path,
            });
        }
    }
    specs
        .iter()
        .zip(binaries)
        .map(|(spec, libs)| write_fmu(spec, &libs, out_dir))
        .collect()
}

/// [`package`]s `specs` and refreshes the checked-in `modelDescription/<Model>.xml`; with
/// `check`, a checked-in file that differs from the generated one is an error instead (nothing
/// is packed). Returns the FMU paths.
pub fn pack(
    specs: &[&FmuSpec],
    out_dir: &Path,
    check: bool,
    platforms: &[Platform],
) -> Result<Vec<PathBuf>, String> {
    let md_dir = workspace_root().join("modelDescription");
    let mut xmls = Vec::new();
    for spec in specs {
        let xml = (spec.model_description)()?;
        let md = md_dir.join(format!("{}.xml", spec.model_name));
        if check && std::fs::read_to_string(&md).ok().as_deref() != Some(xml.as_str()) {
            return Err(format!(
                "{} is stale or missing: run `cargo run -p exosim-cli -- pack` and commit it",
                md.display()
            ));
        }
        xmls.push((md, xml));
    }
    let written = package(specs, out_dir, platforms)?;
    if !check {
        std::fs::create_dir_all(&md_dir)
            .map_err(|e| format!("cannot create {}: {e}", md_dir.display()))?;
        for (md, xml) in xmls {
            std::fs::write(&md, xml).map_err(|e| format!("cannot write {}: {e}", md.display()))?;
        }
    }
    Ok(written)
}

/// Packs every `systems/<name>.ssd` into `<out_dir>/<name>.ssp`: the file as
/// `SystemStructure.ssd` and each FMU it names as `resources/<Model>.fmu`, taken from
/// `out_dir` (so the FMUs must be packed first). Returns the archive paths.
pub fn pack_systems(out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let dir = workspace_root().join("systems");
    let mut ssds: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ssd"))
        .collect();
    ssds.sort();
    let mut written = Vec::new();
    for ssd in ssds {
        let text = std::fs::read_to_string(&ssd)
            .map_err(|e| format!("cannot read {}: {e}", ssd.display()))?;
        let decl = exosim::master::ssp::SystemStructure::parse(&text, &ssd, &dir)
            .map_err(|e| e.to_string())?;
        let mut entries: Vec<String> = Vec::new();
        for c in &decl.components {
            if !entries.contains(&c.source) {
                entries.push(c.source.clone());
            }
        }
        let mut files = Vec::new();
        for entry in &entries {
            let name = entry.strip_prefix("resources/").ok_or_else(|| {
                format!(
                    "{}: source \"{entry}\" is not under resources/",
                    ssd.display()
                )
            })?;
            files.push(out_dir.join(name));
        }
        let resources: Vec<(&str, &Path)> = entries
            .iter()
            .map(String::as_str)
            .zip(files.iter().map(PathBuf::as_path))
            .collect();
        let stem = ssd.file_stem().and_then(|s| s.to_str()).unwrap_or("system");
        let out = out_dir.join(format!("{stem}.ssp"));
        exosim::master::ssp::write_ssp(&text, &resources, &out).map_err(|e| e.to_string())?;
        written.push(out);
    }
    Ok(written)
}
