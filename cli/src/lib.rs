//! The FMUs exosim builds, and the `pack` job of the `exosim` command.

use std::path::{Path, PathBuf};
use std::process::Command;

use exosim::pack::{write_fmu, FmuSpec};

/// Every FMU of the library: its crate and its model.
pub const FMUS: &[FmuSpec] = &[FmuSpec::of::<pid_controller::PidController>(
    "pid_controller",
)];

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

/// Builds the cdylib of `spec` in release mode with its `fmu` feature and returns its path.
pub fn build_library(spec: &FmuSpec) -> Result<PathBuf, String> {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(&cargo)
        .current_dir(&root)
        .args([
            "build",
            "--release",
            "--lib",
            "-p",
            spec.crate_name,
            "--features",
            "fmu",
        ])
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("building {} failed ({status})", spec.crate_name));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let lib = target
        .join("release")
        .join(format!("lib{}.so", spec.crate_name));
    if !lib.exists() {
        return Err(format!("the build left no {}", lib.display()));
    }
    Ok(lib)
}

/// Writes `modelDescription/<Model>.xml` and `<out_dir>/<Model>.fmu` for `spec`.
pub fn pack(spec: &FmuSpec, out_dir: &Path) -> Result<PathBuf, String> {
    let lib = build_library(spec)?;
    let xml = (spec.model_description)()?;
    let md_dir = workspace_root().join("modelDescription");
    std::fs::create_dir_all(&md_dir)
        .map_err(|e| format!("cannot create {}: {e}", md_dir.display()))?;
    let md = md_dir.join(format!("{}.xml", spec.model_name));
    std::fs::write(&md, xml).map_err(|e| format!("cannot write {}: {e}", md.display()))?;
    write_fmu(spec, &lib, out_dir)
}
