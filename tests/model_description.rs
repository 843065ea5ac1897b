//! The checked-in modelDescription/<Model>.xml files are what the Rust declarations generate
//! (regenerate with `cargo run -p exosim-cli -- pack`), and every declaration is valid.

use exosim::pack::check_declaration;

#[test]
fn checked_in_model_descriptions_are_up_to_date() {
    let root = exosim_cli::workspace_root();
    for spec in exosim_cli::FMUS {
        let generated = (spec.model_description)().expect("valid declaration");
        let path = root
            .join("modelDescription")
            .join(format!("{}.xml", spec.model_name));
        let checked_in = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; run `cargo run -p exosim-cli -- pack`",
                path.display()
            )
        });
        assert!(
            generated == checked_in,
            "{} is stale: the declaration of {} changed; run `cargo run -p exosim-cli -- pack` and commit it",
            path.display(),
            spec.model_name
        );
    }
}

#[test]
fn the_pid_declaration_is_valid_and_the_guid_is_stable() {
    use pid_controller::PidController as Pid;
    check_declaration(&exosim::fmi2::variables::<Pid>()).unwrap();
    assert_eq!(exosim::fmi2::guid::<Pid>(), exosim::fmi2::guid::<Pid>());
    assert!(exosim::fmi2::guid::<Pid>().starts_with('{'));
}

#[test]
fn declaration_errors_are_found() {
    use exosim::model::{Causality, Variability, Variable, VariableType};
    let base = exosim::fmi2::variables::<pid_controller::PidController>()[0];
    let bad = Variable {
        name: "p",
        value_reference: 0,
        kind: VariableType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: Some("furlong"),
        start: None,
        ..base
    };
    let e = check_declaration(&[bad]).unwrap_err();
    assert!(
        e.contains("furlong") && e.contains("needs a start value"),
        "{e}"
    );
}

#[test]
fn readme_interface_tables_are_up_to_date() {
    let readme = std::fs::read_to_string(exosim_cli::workspace_root().join("README.md")).unwrap();
    for spec in exosim_cli::FMUS {
        let table = (spec.interface_table)();
        assert!(
            readme.contains(&table),
            "README.md lacks the current interface table of {}; paste `cargo run -p exosim-cli -- list --tables`",
            spec.model_name
        );
    }
}

#[test]
fn every_checked_in_model_description_belongs_to_an_fmu() {
    let dir = exosim_cli::workspace_root().join("modelDescription");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        assert!(
            exosim_cli::find(&stem).is_some(),
            "{} has no FMU in cli/src/lib.rs FMUS",
            path.display()
        );
    }
}
