//! The FMUs exosim builds, and the `pack` job of the `exosim` command.

#![warn(missing_docs)]

pub mod demo;

use std::path::{Path, PathBuf};
use std::process::Command;

use exosim::pack::{write_fmu, FmuSpec};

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

/// Builds the cdylibs of `specs` in release mode with their `fmu` feature (one cargo call) and
/// returns their paths.
pub fn build_libraries(specs: &[&FmuSpec]) -> Result<Vec<PathBuf>, String> {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(&root).args(["build", "--release", "--lib"]);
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
        return Err(format!("building the FMU libraries failed ({status})"));
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    specs
        .iter()
        .map(|s| {
            let lib = target
                .join("release")
                .join(format!("lib{}.so", s.crate_name));
            if lib.exists() {
                Ok(lib)
            } else {
                Err(format!("the build left no {}", lib.display()))
            }
        })
        .collect()
}

/// Builds `specs`, writes `<out_dir>/<Model>.fmu` for each and refreshes the checked-in
/// `modelDescription/<Model>.xml`; with `check`, a checked-in file that differs from the
/// generated one is an error instead (nothing is packed). Returns the FMU paths.
pub fn pack(specs: &[&FmuSpec], out_dir: &Path, check: bool) -> Result<Vec<PathBuf>, String> {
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
    let libs = build_libraries(specs)?;
    std::fs::create_dir_all(&md_dir)
        .map_err(|e| format!("cannot create {}: {e}", md_dir.display()))?;
    let mut written = Vec::new();
    for ((spec, lib), (md, xml)) in specs.iter().zip(libs).zip(xmls) {
        if !check {
            std::fs::write(&md, xml).map_err(|e| format!("cannot write {}: {e}", md.display()))?;
        }
        written.push(write_fmu(spec, &lib, out_dir)?);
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
