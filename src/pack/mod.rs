//! The packer: `modelDescription.xml`, the documentation page and the `.fmu` archive, all
//! generated from the Rust declaration of a model (never by loading its library).

pub mod structure;

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use quick_xml::escape::escape;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use crate::fmi2::{self, LOG_CATEGORIES};
use crate::model::units::{self, BASE_NAMES};
use crate::model::{Causality, Enumeration, Initial, Model, Variable, VariableType};

/// What the packer needs to know about one FMU crate.
#[derive(Clone, Copy)]
pub struct FmuSpec {
    /// Cargo package name of the FMU crate (its cdylib is `lib<crate_name>.so`).
    pub crate_name: &'static str,
    /// Model name = model identifier = file name of the FMU.
    pub model_name: &'static str,
    /// Generates `modelDescription.xml`.
    pub model_description: fn() -> Result<String, String>,
    /// Generates `documentation/index.html`.
    pub documentation: fn() -> String,
    /// Generates the Markdown interface table for the README.
    pub interface_table: fn() -> String,
}

impl FmuSpec {
    /// The spec of model `M` built from crate `crate_name`.
    pub const fn of<M: Model>(crate_name: &'static str) -> Self {
        Self {
            crate_name,
            model_name: M::INFO.name,
            model_description: model_description::<M>,
            documentation: documentation::<M>,
            interface_table: interface_table::<M>,
        }
    }
}

fn num(v: f64) -> String {
    crate::model::fmt_num(v)
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_name(v: crate::model::Variability) -> &'static str {
    use crate::model::Variability::*;
    match v {
        Constant => "constant",
        Fixed => "fixed",
        Tunable => "tunable",
        Discrete => "discrete",
        Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Problems in a model's declaration that would make an invalid FMU (checked before writing).
pub fn check_declaration(vars: &[Variable]) -> Result<(), String> {
    let mut problems = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        if v.value_reference as usize != i {
            problems.push(format!(
                "{}: value reference {} is not its index {i}",
                v.name, v.value_reference
            ));
        }
        if vars[..i].iter().any(|o| o.name == v.name) {
            problems.push(format!("{}: declared twice", v.name));
        }
        for u in [v.unit, v.display_unit].into_iter().flatten() {
            let known = units::unit(u).is_some()
                || v.unit
                    .and_then(units::unit)
                    .is_some_and(|un| un.display.iter().any(|d| d.name == u));
            if !known {
                problems.push(format!(
                    "{}: unit or display unit \"{u}\" is not in exosim::model::units",
                    v.name
                ));
            }
        }
        let initial = v.effective_initial();
        let needs_start = v.causality == Causality::Input
            || matches!(initial, Some(Initial::Exact | Initial::Approx));
        if needs_start && v.start.is_none() {
            problems.push(format!("{}: needs a start value", v.name));
        }
        if initial == Some(Initial::Calculated) && v.start.is_some() {
            problems.push(format!(
                "{}: initial=\"calculated\" must not have a start value",
                v.name
            ));
        }
        if v.kind != VariableType::Real && v.variability == crate::model::Variability::Continuous {
            problems.push(format!("{}: only Real variables can be continuous", v.name));
        }
        if let (Some(a), Some(b)) = (v.min, v.max) {
            if a > b {
                problems.push(format!("{}: min {a} > max {b}", v.name));
            }
        }
        if let (Some(s), Some(a)) = (v.start, v.min) {
            if s < a {
                problems.push(format!("{}: start {s} < min {a}", v.name));
            }
        }
        if let (Some(s), Some(b)) = (v.start, v.max) {
            if s > b {
                problems.push(format!("{}: start {s} > max {b}", v.name));
            }
        }
        if let Some(e) = v.enumeration {
            if vars
                .iter()
                .filter_map(|o| o.enumeration)
                .any(|o| o.name == e.name && o != e)
            {
                problems.push(format!(
                    "{}: enumeration {} is declared with other items elsewhere",
                    v.name, e.name
                ));
            }
            if v.kind != VariableType::Integer {
                problems.push(format!(
                    "{}: only Integer variables can be enumerations",
                    v.name
                ));
            }
        }
        for d in v.depends_on.unwrap_or(&[]) {
            if !vars.iter().any(|o| {
                o.name == *d && (o.causality == Causality::Input || o.state_index.is_some())
            }) {
                problems.push(format!(
                    "{}: depends on \"{d}\", which is no input or state",
                    v.name
                ));
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("\n"))
    }
}

type Xml = Writer<Vec<u8>>;

fn empty(w: &mut Xml, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e)).expect("writing to memory");
}

fn open(w: &mut Xml, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e)).expect("writing to memory");
}

fn close(w: &mut Xml, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name)))
        .expect("writing to memory");
}

/// `modelDescription.xml` of model `M` (FMI 2.0, Model Exchange and Co-Simulation).
pub fn model_description<M: Model>() -> Result<String, String> {
    let vars = fmi2::variables::<M>();
    check_declaration(&vars).map_err(|e| format!("{}: {e}", M::INFO.name))?;
    let info = M::INFO;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("writing to memory");
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.name.into()),
            ("guid", fmi2::guid::<M>()),
            ("description", info.description.into()),
            (
                "generationTool",
                format!("exosim {}", env!("CARGO_PKG_VERSION")),
            ),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    let common = [
        ("canGetAndSetFMUstate", "true".to_string()),
        ("canSerializeFMUstate", "true".into()),
        ("providesDirectionalDerivative", "true".into()),
        ("canNotUseMemoryManagementFunctions", "true".into()),
    ];
    let mut me = vec![
        ("modelIdentifier", info.name.to_string()),
        ("completedIntegratorStepNotNeeded", "true".into()),
    ];
    me.extend(common.iter().cloned());
    empty(&mut w, "ModelExchange", &me);
    let mut cs = vec![
        ("modelIdentifier", info.name.to_string()),
        ("canHandleVariableCommunicationStepSize", "true".into()),
        ("canInterpolateInputs", "true".into()),
        ("maxOutputDerivativeOrder", "1".into()),
    ];
    cs.extend(common.iter().cloned());
    empty(&mut w, "CoSimulation", &cs);

    let mut used: Vec<&str> = vars.iter().filter_map(|v| v.unit).collect();
    used.sort();
    used.dedup();
    if !used.is_empty() {
        open(&mut w, "UnitDefinitions", &[]);
        for name in used {
            let u = units::unit(name).expect("checked by check_declaration");
            open(&mut w, "Unit", &[("name", u.name.into())]);
            let base: Vec<(&str, String)> = BASE_NAMES
                .iter()
                .zip(u.base)
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| (*n, e.to_string()))
                .collect();
            empty(&mut w, "BaseUnit", &base);
            for d in u.display {
                let mut a = vec![("name", d.name.to_string()), ("factor", num(d.factor))];
                if d.offset != 0.0 {
                    a.push(("offset", num(d.offset)));
                }
                empty(&mut w, "DisplayUnit", &a);
            }
            close(&mut w, "Unit");
        }
        close(&mut w, "UnitDefinitions");
    }

    let mut enumerations: Vec<&Enumeration> = vars.iter().filter_map(|v| v.enumeration).collect();
    enumerations.sort_by_key(|e| e.name);
    enumerations.dedup_by_key(|e| e.name);
    if !enumerations.is_empty() {
        open(&mut w, "TypeDefinitions", &[]);
        for e in enumerations {
            open(&mut w, "SimpleType", &[("name", e.name.into())]);
            open(&mut w, "Enumeration", &[]);
            for (i, item) in e.items.iter().enumerate() {
                empty(
                    &mut w,
                    "Item",
                    &[("name", item.to_string()), ("value", (i + 1).to_string())],
                );
            }
            close(&mut w, "Enumeration");
            close(&mut w, "SimpleType");
        }
        close(&mut w, "TypeDefinitions");
    }

    open(&mut w, "LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        empty(
            &mut w,
            "Category",
            &[
                ("name", name.to_string()),
                ("description", description.to_string()),
            ],
        );
    }
    close(&mut w, "LogCategories");

    let (start, stop, step) = info.default_experiment;
    empty(
        &mut w,
        "DefaultExperiment",
        &[
            ("startTime", num(start)),
            ("stopTime", num(stop)),
            ("tolerance", num(fmi2::DEFAULT_TOLERANCE)),
            ("stepSize", num(step)),
        ],
    );

    let index_of = |name: &str| vars.iter().position(|v| v.name == name).map(|i| i + 1);
    open(&mut w, "ModelVariables", &[]);
    for (i, v) in vars.iter().enumerate() {
        let mut a = vec![
            ("name", v.name.to_string()),
            ("valueReference", v.value_reference.to_string()),
        ];
        if !v.description.is_empty() {
            a.push(("description", v.description.into()));
        }
        a.push(("causality", causality_name(v.causality).into()));
        a.push(("variability", variability_name(v.variability).into()));
        if let Some(init) = v.initial {
            a.push(("initial", initial_name(init).into()));
        }
        w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
            " index {} ",
            i + 1
        ))))
        .expect("writing to memory");
        open(&mut w, "ScalarVariable", &a);
        let mut t: Vec<(&str, String)> = Vec::new();
        if let Some(e) = v.enumeration {
            t.push(("declaredType", e.name.to_string()));
        }
        if v.kind == VariableType::Real {
            if let Some(u) = v.unit {
                t.push(("unit", u.into()));
            }
            if let Some(d) = v.display_unit {
                t.push(("displayUnit", d.into()));
            }
        }
        if let Some(s) = v.start {
            t.push((
                "start",
                match v.kind {
                    VariableType::Boolean => (s != 0.0).to_string(),
                    VariableType::Integer => (s as i64).to_string(),
                    VariableType::Real => num(s),
                },
            ));
        }
        if let Some(d) = v.derivative_of {
            t.push(("derivative", (d + 1).to_string()));
        }
        if v.kind != VariableType::Boolean {
            let fmt = |x: f64| {
                if v.kind == VariableType::Integer {
                    (x as i64).to_string()
                } else {
                    num(x)
                }
            };
            if let Some(m) = v.min {
                t.push(("min", fmt(m)));
            }
            if let Some(m) = v.max {
                t.push(("max", fmt(m)));
            }
        }
        if v.kind == VariableType::Real {
            if let Some(n) = v.nominal {
                t.push(("nominal", num(n)));
            }
        }
        let tag = match (v.kind, v.enumeration) {
            (VariableType::Integer, Some(_)) => "Enumeration",
            (VariableType::Real, _) => "Real",
            (VariableType::Integer, None) => "Integer",
            (VariableType::Boolean, _) => "Boolean",
        };
        empty(&mut w, tag, &t);
        close(&mut w, "ScalarVariable");
    }
    close(&mut w, "ModelVariables");

    open(&mut w, "ModelStructure", &[]);
    let outputs: Vec<(usize, &Variable)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        open(&mut w, "Outputs", &[]);
        for (i, v) in &outputs {
            let mut a = vec![("index", (i + 1).to_string())];
            if let Some(deps) = v.depends_on {
                let mut idx: Vec<usize> = deps.iter().filter_map(|d| index_of(d)).collect();
                idx.sort();
                a.push((
                    "dependencies",
                    idx.iter()
                        .map(|x| x.to_string())
                        .collect::<Vec<_>>()
                        .join(" "),
                ));
                a.push(("dependenciesKind", vec!["dependent"; idx.len()].join(" ")));
            }
            empty(&mut w, "Unknown", &a);
        }
        close(&mut w, "Outputs");
    }
    // Dependencies as `dependencies` + `dependenciesKind` attributes (1-based indices).
    let deps_attrs = |a: &mut Vec<(&str, String)>, deps: &[u32]| {
        let mut idx: Vec<u32> = deps.iter().map(|d| d + 1).collect();
        idx.sort();
        a.push((
            "dependencies",
            idx.iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(" "),
        ));
        a.push(("dependenciesKind", vec!["dependent"; idx.len()].join(" ")));
    };
    let der_deps = structure::derivative_dependencies::<M>();
    let derivatives: Vec<(usize, &Variable)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.derivative_of.is_some())
        .collect();
    if !derivatives.is_empty() {
        open(&mut w, "Derivatives", &[]);
        for (i, v) in derivatives {
            let state = v.derivative_of.expect("filtered") as usize;
            let mut a = vec![("index", (i + 1).to_string())];
            deps_attrs(&mut a, &der_deps[vars[state].state_index.expect("a state")]);
            empty(&mut w, "Unknown", &a);
        }
        close(&mut w, "Derivatives");
    }
    let initial_unknowns: Vec<u32> = vars
        .iter()
        .filter(|v| {
            let calc = matches!(
                v.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            );
            (v.causality == Causality::Output && calc)
                || v.causality == Causality::CalculatedParameter
                || ((v.state_index.is_some() || v.derivative_of.is_some()) && calc)
        })
        .map(|v| v.value_reference)
        .collect();
    if !initial_unknowns.is_empty() {
        let init_deps = structure::initial_dependencies::<M>(&initial_unknowns);
        open(&mut w, "InitialUnknowns", &[]);
        for (vr, deps) in initial_unknowns.iter().zip(&init_deps) {
            let mut a = vec![("index", (vr + 1).to_string())];
            deps_attrs(&mut a, deps);
            empty(&mut w, "Unknown", &a);
        }
        close(&mut w, "InitialUnknowns");
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8 XML");
    text.push('\n');
    Ok(text)
}

fn range_text(v: &Variable) -> String {
    v.range().unwrap_or_default()
}

fn start_text(v: &Variable) -> String {
    match (v.start, v.kind) {
        (None, _) => String::new(),
        (Some(s), VariableType::Boolean) => (s != 0.0).to_string(),
        (Some(s), _) => num(s),
    }
}

/// Rows of the interface tables: name, causality, type, unit, start, range, description.
fn rows<M: Model>() -> Vec<[String; 7]> {
    fmi2::variables::<M>()
        .iter()
        .map(|v| {
            let mut unit = v.unit.unwrap_or("").to_string();
            if let Some(d) = v.display_unit {
                unit = format!("{unit} (shown in {d})");
            }
            [
                v.name.to_string(),
                causality_name(v.causality).to_string(),
                match v.enumeration {
                    Some(e) => {
                        let items: Vec<String> = e
                            .items
                            .iter()
                            .enumerate()
                            .map(|(i, n)| format!("{}={n}", i + 1))
                            .collect();
                        format!("Enumeration {} ({})", e.name, items.join(", "))
                    }
                    None => format!("{:?}", v.kind),
                },
                unit,
                start_text(v),
                range_text(v),
                v.description.to_string(),
            ]
        })
        .collect()
}

/// The interface of model `M` as a Markdown table (for the README).
pub fn interface_table<M: Model>() -> String {
    let mut s = String::new();
    writeln!(
        s,
        "| name | causality | type | unit | start | range | description |"
    )
    .ok();
    writeln!(s, "|---|---|---|---|---|---|---|").ok();
    for r in rows::<M>() {
        let cells: Vec<String> = r.iter().map(|c| c.replace('|', "\\|")).collect();
        writeln!(s, "| {} |", cells.join(" | ")).ok();
    }
    s
}

/// `documentation/index.html`: what the model is, its equations, every variable.
pub fn documentation<M: Model>() -> String {
    let info = M::INFO;
    let mut s = String::new();
    writeln!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{0}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}</style>\n\
         </head>\n<body>\n<h1>{0}</h1>\n<p>{1}</p>",
        escape(info.name),
        escape(info.description)
    )
    .ok();
    writeln!(s, "<h2>Equations</h2>\n<pre>").ok();
    for e in info.equations {
        writeln!(s, "{}", escape(*e)).ok();
    }
    writeln!(s, "</pre>").ok();
    writeln!(
        s,
        "<p>FMI 2.0, Model Exchange and Co-Simulation in one binary. In Co-Simulation the inputs are held \
         constant over each communication step (or follow the derivatives given by \
         <code>fmi2SetRealInputDerivatives</code>) and the states are integrated by an L-stable, \
         error-controlled method ({}; diffsol's ESDIRK34 where a model has no analytic Jacobian) whose \
         global error at the communication points, relative to each state's range, the relative \
         tolerance <code>{}</code> (default {}) is to bound (the measured cases: the \
         project's README). Exported by exosim {}.</p>",
        M::INTEGRATOR.description(),
        fmi2::TOLERANCE_NAME,
        fmi2::DEFAULT_TOLERANCE,
        env!("CARGO_PKG_VERSION")
    )
    .ok();
    writeln!(s, "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>").ok();
    for r in rows::<M>() {
        let cells: Vec<String> = r
            .iter()
            .map(|c| format!("<td>{}</td>", escape(c.as_str())))
            .collect();
        writeln!(s, "<tr>{}</tr>", cells.concat()).ok();
    }
    writeln!(s, "</table>\n</body>\n</html>").ok();
    s
}

/// One platform's shared library of an FMU: `binaries/<platform>/<Model>.<extension>`.
#[derive(Clone, Debug)]
pub struct PlatformBinary {
    /// FMI 2.0 platform folder: `linux64`, `win64` or `darwin64`.
    pub platform: &'static str,
    /// File extension there: `so`, `dll` or `dylib`.
    pub extension: &'static str,
    /// The built library.
    pub path: PathBuf,
}

/// Writes `<out_dir>/<Model>.fmu` from the generated XML and documentation and one built shared
/// library per platform; returns the archive's path.
pub fn write_fmu(
    spec: &FmuSpec,
    binaries: &[PlatformBinary],
    out_dir: &Path,
) -> Result<PathBuf, String> {
    if binaries.is_empty() {
        return Err(format!("{}: no binary to pack", spec.model_name));
    }
    let xml = (spec.model_description)()?;
    let html = (spec.documentation)();
    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("modelDescription.xml".into(), xml.into_bytes())];
    for b in binaries {
        let data =
            std::fs::read(&b.path).map_err(|e| format!("cannot read {}: {e}", b.path.display()))?;
        entries.push((
            format!(
                "binaries/{}/{}.{}",
                b.platform, spec.model_name, b.extension
            ),
            data,
        ));
    }
    entries.push(("documentation/index.html".into(), html.into_bytes()));
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", spec.model_name));
    let file = std::fs::File::create(&path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, data) in &entries {
        zip.start_file(name.as_str(), options)
            .and_then(|_| zip.write_all(data).map_err(Into::into))
            .map_err(|e| format!("cannot write {name} into {}: {e}", path.display()))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", path.display()))?;
    Ok(path)
}
