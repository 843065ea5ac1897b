//! Integration tests of the importer and the co-simulation master (`exosim::master`) on the
//! foreign C FMUs of `tests/fmus/` (built against fmpy's official FMI 2.0 headers by
//! `common/foreign.rs`). Systems are SSP archives written into a temporary folder with
//! [`write_ssp`] from SSD text written here.
//!
//! Every test compares against an analytic oracle (closed forms of the coupling schemes, the
//! linear-stability theory of physics.md 5.2) or an independent fine-step run, with the tolerance
//! stated where it is asserted.

#[path = "common/foreign.rs"]
mod foreign;

use std::f64::consts::PI;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use exosim::master::ssp::write_ssp;
use exosim::master::{
    self, Algorithm, CsvWriter, Observer, Recorder, StepInfo, System, SystemOptions,
};

// ---------------------------------------------------------------------------------------------
// Helpers

/// One component of a test system: instance name, FMU name of `tests/fmus` (or of an edited
/// copy), inline Real parameter values.
type Comp<'a> = (&'a str, &'a str, &'a [(&'a str, f64)]);

/// One connection of a test system: `from.var -> to.var`, optionally with an SSP
/// `LinearTransformation` (factor, offset).
struct Link<'a> {
    from: (&'a str, &'a str),
    to: (&'a str, &'a str),
    transformation: Option<(f64, f64)>,
}

fn link<'a>(from: &'a str, to: &'a str) -> Link<'a> {
    let split = |s: &'a str| s.split_once('.').expect("component.variable");
    Link {
        from: split(from),
        to: split(to),
        transformation: None,
    }
}

/// SSD text of a flat system: `components` are (instance name, FMU name of `tests/fmus`, inline
/// Real parameter values); every connector a link uses is declared (start: output, end: input);
/// `master` is the attribute text of exosim's `Master` annotation element and `master_children`
/// its content; `extra_component` is spliced into every component (parameter bindings).
fn ssd_text(
    components: &[Comp],
    links: &[Link],
    stop_time: f64,
    master: &str,
    master_children: &str,
    extra_component: &[(&str, &str)],
) -> String {
    let mut s = String::from(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="test"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="root">
    <ssd:Elements>
"#,
    );
    for (name, fmu, params) in components {
        s += &format!("      <ssd:Component name=\"{name}\" source=\"resources/{fmu}.fmu\">\n");
        s += "        <ssd:Connectors>\n";
        let mut declared: Vec<&str> = Vec::new();
        for l in links {
            for ((comp, var), kind) in [(l.from, "output"), (l.to, "input")] {
                if comp == *name && !declared.contains(&var) {
                    declared.push(var);
                    s += &format!(
                        "          <ssd:Connector name=\"{var}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>\n"
                    );
                }
            }
        }
        s += "        </ssd:Connectors>\n";
        if !params.is_empty() {
            s += "        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>\n";
            s += "          <ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\n";
            for (p, v) in *params {
                s += &format!(
                    "            <ssv:Parameter name=\"{p}\"><ssv:Real value=\"{v:e}\"/></ssv:Parameter>\n"
                );
            }
            s += "          </ssv:Parameters></ssv:ParameterSet>\n";
            s += "        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n";
        }
        for (c, text) in extra_component {
            if c == name {
                s += text;
            }
        }
        s += "      </ssd:Component>\n";
    }
    s += "    </ssd:Elements>\n    <ssd:Connections>\n";
    for l in links {
        let (a, av) = l.from;
        let (b, bv) = l.to;
        match l.transformation {
            None => {
                s += &format!(
                    "      <ssd:Connection startElement=\"{a}\" startConnector=\"{av}\" endElement=\"{b}\" endConnector=\"{bv}\"/>\n"
                )
            }
            Some((f, o)) => {
                s += &format!(
                    "      <ssd:Connection startElement=\"{a}\" startConnector=\"{av}\" endElement=\"{b}\" endConnector=\"{bv}\">\n\
                     <ssc:LinearTransformation factor=\"{f}\" offset=\"{o}\"/></ssd:Connection>\n"
                )
            }
        }
    }
    s += "    </ssd:Connections>\n  </ssd:System>\n";
    s += &format!("  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{stop_time}\"/>\n");
    s += &format!(
        "  <ssd:Annotations><ssc:Annotation type=\"org.exosim.master\"><Master {master}>{master_children}</Master></ssc:Annotation></ssd:Annotations>\n"
    );
    s += "</ssd:SystemStructureDescription>\n";
    s
}

/// Writes `dir/<name>.ssp` from `ssd` with the FMUs `(FMU name, path)` as `resources/<name>.fmu`.
fn ssp(dir: &Path, name: &str, ssd: &str, fmus: &[(&str, &Path)]) -> PathBuf {
    let entries: Vec<(String, &Path)> = fmus
        .iter()
        .map(|(n, p)| (format!("resources/{n}.fmu"), *p))
        .collect();
    let refs: Vec<(&str, &Path)> = entries.iter().map(|(e, p)| (e.as_str(), *p)).collect();
    let out = dir.join(format!("{name}.ssp"));
    write_ssp(ssd, &refs, &out).unwrap_or_else(|e| panic!("write_ssp {}: {e}", out.display()));
    out
}

/// The SSP of `components` (instance, FMU name of `tests/fmus`, parameters) and `links`.
fn system_ssp(
    dir: &Path,
    components: &[Comp],
    links: &[Link],
    stop_time: f64,
    master: &str,
    master_children: &str,
) -> PathBuf {
    let text = ssd_text(components, links, stop_time, master, master_children, &[]);
    let mut fmus: Vec<(&str, PathBuf)> = Vec::new();
    for (_, f, _) in components {
        if !fmus.iter().any(|(n, _)| n == f) {
            fmus.push((f, foreign::c_fmu(f)));
        }
    }
    let refs: Vec<(&str, &Path)> = fmus.iter().map(|(n, p)| (*n, p.as_path())).collect();
    ssp(dir, "system", &text, &refs)
}

fn load(path: &Path) -> System {
    load_with(path, &SystemOptions::default())
}

fn load_with(path: &Path, options: &SystemOptions) -> System {
    master::load(path, options).unwrap_or_else(|e| panic!("loading {}: {e}", path.display()))
}

/// The load error of `path` (panics if it loads).
fn load_error(path: &Path, options: &SystemOptions) -> String {
    match master::load(path, options) {
        Ok(_) => panic!("{} loaded, but an error was expected", path.display()),
        Err(e) => e.to_string(),
    }
}

fn run(system: &mut System) -> (Recorder, master::Summary) {
    let mut rec = Recorder::default();
    let summary = system
        .run(&mut [&mut rec as &mut dyn Observer])
        .unwrap_or_else(|e| panic!("run: {e}"));
    (rec, summary)
}

fn column(rec: &Recorder, name: &str) -> Vec<f64> {
    rec.column(name)
        .unwrap_or_else(|| panic!("{name} not recorded (recorded: {:?})", rec.names))
}

fn index_of(system: &System, name: &str) -> usize {
    system
        .components
        .iter()
        .position(|c| c.name == name)
        .unwrap_or_else(|| panic!("no component {name}"))
}

/// Copies the zip `src` to `dst`, passing each entry through `edit(name, bytes)`: `None` drops
/// the entry, `Some((new_name, new_bytes))` writes it.
fn rezip(src: &Path, dst: &Path, edit: impl Fn(&str, Vec<u8>) -> Option<(String, Vec<u8>)>) {
    let mut input = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut out = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    for i in 0..input.len() {
        let mut entry = input.by_index(i).unwrap();
        let name = entry.name().to_string();
        let mut data = Vec::new();
        entry.read_to_end(&mut data).unwrap();
        if let Some((name, data)) = edit(&name, data) {
            out.start_file(name.as_str(), options).unwrap();
            out.write_all(&data).unwrap();
        }
    }
    out.finish().unwrap();
}

/// Copies a foreign FMU to `dst` with its modelDescription.xml passed through `edit`.
fn edited_fmu(name: &str, dst: &Path, edit: impl Fn(String) -> String) -> PathBuf {
    rezip(&foreign::c_fmu(name), dst, |entry, data| {
        if entry == "modelDescription.xml" {
            let text = String::from_utf8(data).unwrap();
            let edited = edit(text.clone());
            assert_ne!(
                edited, text,
                "the edit of {name}'s modelDescription.xml changed nothing"
            );
            Some((entry.to_string(), edited.into_bytes()))
        } else {
            Some((entry.to_string(), data))
        }
    });
    dst.to_path_buf()
}

/// Least-squares slope of `y` against `x`.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

// ---------------------------------------------------------------------------------------------
// 1. Stability of the stiff mass-spring coupling (physics.md 5.2)

const K: f64 = 2e7;
const M: f64 = 20.0;
const OMEGA: f64 = 1000.0; // sqrt(K / M)
const ZETA: f64 = 0.05; // the Mass FMU's default c = 2 * 0.05 * sqrt(K * M) = 2000 N.s/m

/// Result of one stability run.
struct Growth {
    /// Fitted amplitude factor per undamped period 2 pi / omega.
    per_period: f64,
    /// Fitted amplitude factor per damped period 2 pi / (omega sqrt(1 - zeta^2)).
    per_damped_period: f64,
    /// Largest energy over the run relative to the initial energy.
    max_energy_ratio: f64,
    /// Gauss-Seidel order, as component names.
    order: Vec<String>,
}

/// Mass (v0 = 0.1 m/s) + Spring (k = 2e7 N/m) with Mass.F <- Spring.F, Spring.v <- Mass.v,
/// Spring.x <- Mass.x, stepped by `algorithm` at H = omega_h / omega for `periods` undamped
/// periods. The Spring is listed first in the file, so the Gauss-Seidel order is the master's
/// choice, not the file's. The amplitude factor per period is measured robustly: a least-squares
/// fit of ln E(t), E = m v^2/2 + F^2/(2k), over every communication point, gives
/// exp(slope / 2 * period).
fn stability(algorithm: Algorithm, omega_h: f64, damping: Option<f64>, periods: f64) -> Growth {
    stability_coupled(algorithm, omega_h, damping, periods, true)
}

/// [`stability`] with the iterative scheme's Hermite coupling on or off (off: every input held
/// at the trapezoidal value), set by the .ssd's `coupling` attribute.
fn stability_coupled(
    algorithm: Algorithm,
    omega_h: f64,
    damping: Option<f64>,
    periods: f64,
    hermite: bool,
) -> Growth {
    let dir = tempfile::tempdir().unwrap();
    let mass_params: Vec<(&str, f64)> = match damping {
        Some(c) => vec![("c", c)],
        None => vec![],
    };
    let path = system_ssp(
        dir.path(),
        &[("spring", "Spring", &[]), ("mass", "Mass", &mass_params)],
        &[
            link("spring.F", "mass.F"),
            link("mass.v", "spring.v"),
            link("mass.x", "spring.x"),
        ],
        1.0,
        if hermite {
            r#"coupling="hermite""#
        } else {
            r#"coupling="hold""#
        },
        "",
    );
    let mut system = load(&path);
    assert_eq!(
        system.settings.hermite_coupling, hermite,
        "the .ssd's coupling"
    );
    let h = omega_h / OMEGA;
    let period = 2.0 * PI / OMEGA;
    system.settings.algorithm = algorithm;
    system.settings.step_size = h;
    system.settings.stop_time = (periods * period / h).round() * h;
    system.settings.tolerance = 1e-9;
    system.settings.max_iterations = 100;
    let order = system
        .order
        .iter()
        .map(|&i| system.components[i].name.clone())
        .collect();
    let (rec, _) = run(&mut system);
    let (t, v, f) = (
        column(&rec, "time"),
        column(&rec, "mass.v"),
        column(&rec, "spring.F"),
    );
    let energy: Vec<f64> = v
        .iter()
        .zip(&f)
        .map(|(v, f)| M * v * v / 2.0 + f * f / (2.0 * K))
        .collect();
    let ln_e: Vec<f64> = energy.iter().map(|e| e.ln()).collect();
    let s = slope(&t, &ln_e);
    let zeta = if damping == Some(0.0) { 0.0 } else { ZETA };
    let damped_period = period / (1.0 - zeta * zeta).sqrt();
    Growth {
        per_period: (s / 2.0 * period).exp(),
        per_damped_period: (s / 2.0 * damped_period).exp(),
        max_energy_ratio: energy.iter().cloned().fold(0.0, f64::max) / energy[0],
        order,
    }
}

const ITERATIVE: Algorithm = Algorithm::Iterative { theta: 0.5 };

#[test]
fn stability_undamped_jacobi_grows_as_theory_iterative_conserves_gauss_seidel_bounded() {
    for omega_h in [0.5f64, 0.1] {
        // Oracle (physics.md 5.2): Jacobi with exact sub-models and held inputs is the map
        // [[1, wH], [-wH, 1]] in energy-scaled coordinates: |lambda|^2 = 1 + (wH)^2 per step,
        // 2 pi / (wH) steps per period. Tolerance 0.5 % of the factor.
        let theory = (1.0 + omega_h * omega_h).powf(PI / omega_h);
        let jacobi = stability(Algorithm::Jacobi, omega_h, Some(0.0), 6.0);
        println!(
            "undamped wH = {omega_h}: Jacobi {:.5} per period (theory {theory:.5})",
            jacobi.per_period
        );
        assert!(
            (jacobi.per_period / theory - 1.0).abs() < 5e-3,
            "Jacobi at wH = {omega_h}: {} per period, theory {theory}",
            jacobi.per_period
        );

        // Trapezoidal hold (theta = 0.5) of converged iterates is the Cayley map of a skew
        // system: energy conserved exactly. Tolerance 1e-4 on the factor (iteration tolerance
        // 1e-9). The Mass and Spring FMUs give output derivatives and take input derivatives up
        // to order 3, so with Hermite coupling on the scheme couples them by cubic Hermite
        // polynomials (a symmetric collocation: energy conserved to the same tolerance).
        for hermite in [true, false] {
            let iterative = stability_coupled(ITERATIVE, omega_h, Some(0.0), 6.0, hermite);
            println!(
                "undamped wH = {omega_h}: iterative (Hermite {hermite}) {:.7} per period, max E/E0 {:.7}",
                iterative.per_period, iterative.max_energy_ratio
            );
            assert!(
                (iterative.per_period - 1.0).abs() < 1e-4,
                "iterative (Hermite {hermite}) at wH = {omega_h}: {} per period",
                iterative.per_period
            );
            assert!((iterative.max_energy_ratio - 1.0).abs() < 1e-4);
        }

        // Gauss-Seidel is symplectic Euler (det 1, |lambda| = 1 for wH < 2): no growth (fit
        // within 1 %), and the energy stays within the modified-energy bound
        // (1 + wH/2) / (1 - wH/2) of its start.
        let gs = stability(Algorithm::GaussSeidel, omega_h, Some(0.0), 6.0);
        println!(
            "undamped wH = {omega_h}: Gauss-Seidel {:.5} per period, max E/E0 {:.4}",
            gs.per_period, gs.max_energy_ratio
        );
        assert!((gs.per_period - 1.0).abs() < 1e-2, "GS: {}", gs.per_period);
        let bound = (1.0 + omega_h / 2.0) / (1.0 - omega_h / 2.0);
        assert!(
            gs.max_energy_ratio < bound,
            "GS: max E/E0 {}",
            gs.max_energy_ratio
        );
    }
}

#[test]
fn stability_damped_jacobi_grows_gauss_seidel_and_iterative_match_the_monolithic_decay() {
    // Monolithic (exact) decay of the amplitude per damped period.
    let exact = (-2.0 * PI * ZETA / (1.0 - ZETA * ZETA).sqrt()).exp(); // 0.7301

    // Jacobi at wH = 0.5 > 2 zeta = 0.1 (the stability boundary of physics.md 5.2): grows.
    let jacobi = stability(Algorithm::Jacobi, 0.5, None, 6.0);
    println!(
        "damped wH = 0.5: Jacobi {:.4} per damped period",
        jacobi.per_damped_period
    );
    assert!(
        jacobi.per_damped_period > 1.0,
        "{}",
        jacobi.per_damped_period
    );

    // Gauss-Seidel: within 1 % of the monolithic decay; the body goes first by default.
    let gs = stability(Algorithm::GaussSeidel, 0.5, None, 6.0);
    println!(
        "damped wH = 0.5: Gauss-Seidel {:.4} per damped period (exact {exact:.4}), order {:?}",
        gs.per_damped_period, gs.order
    );
    assert!(
        (gs.per_damped_period / exact - 1.0).abs() < 1e-2,
        "{}",
        gs.per_damped_period
    );
    assert_eq!(
        gs.order,
        ["mass", "spring"],
        "the body must step before the force element"
    );

    // Iterative with Hermite coupling (on for these FMUs): bounded and within 1 % at wH = 0.5
    // (measured +0.075 %, of which about +0.07 % is the bias of the log-energy fit, which the
    // exact solution's ln E = -2 zeta omega t - zeta sin(2 omega t) also shows over 6 periods;
    // the held scheme's 1.9 % carries the same bias). Pinned below 0.3 %.
    let it = stability(ITERATIVE, 0.5, None, 6.0);
    println!(
        "damped wH = 0.5: iterative (Hermite) {:.4} per damped period ({:+.3} %)",
        it.per_damped_period,
        (it.per_damped_period / exact - 1.0) * 100.0
    );
    assert!(it.max_energy_ratio <= 1.0 + 1e-9, "{}", it.max_energy_ratio);
    assert!(
        (it.per_damped_period / exact - 1.0).abs() < 3e-3,
        "{}",
        it.per_damped_period
    );

    // The trapezoidal hold (FMUs without input interpolation or output derivatives): bounded,
    // within 2 % at wH = 0.5 (measured 1.9 %: O(H^2)) and 1 % at wH = 0.25.
    let held = stability_coupled(ITERATIVE, 0.5, None, 6.0, false);
    let held_fine = stability_coupled(ITERATIVE, 0.25, None, 6.0, false);
    println!(
        "damped: iterative (held) {:.4} (wH = 0.5), {:.4} (wH = 0.25) per damped period",
        held.per_damped_period, held_fine.per_damped_period
    );
    assert!(
        held.max_energy_ratio <= 1.0 + 1e-9,
        "{}",
        held.max_energy_ratio
    );
    assert!(
        (held.per_damped_period / exact - 1.0).abs() < 2e-2,
        "{}",
        held.per_damped_period
    );
    assert!(
        (held_fine.per_damped_period / exact - 1.0).abs() < 1e-2,
        "{}",
        held_fine.per_damped_period
    );
}

// ---------------------------------------------------------------------------------------------
// 2. Error-controlled variable step

#[test]
fn variable_step_shrinks_at_the_input_jump_meets_its_tolerance_and_counts_rejections() {
    let dir = tempfile::tempdir().unwrap();
    let path = system_ssp(
        dir.path(),
        &[
            ("step", "Step", &[("t_step", 0.5)]),
            ("lag", "Lag", &[("T", 0.05)]),
        ],
        &[link("step.y", "lag.u")],
        1.0,
        r#"algorithm="variable" tolerance="1e-4" stepSize="1e-3" maxStep="0.05""#,
        "",
    );
    // The variable-step run, stepped by hand to see every StepInfo.
    let mut system = load(&path);
    assert_eq!(system.settings.algorithm, Algorithm::Variable);
    let mut infos: Vec<StepInfo> = Vec::new();
    let mut xs = Vec::new();
    while !system.finished() {
        infos.push(system.step().unwrap_or_else(|e| panic!("{e}")));
        xs.push(system.value("lag.x").unwrap());
    }
    let rejected: u32 = infos.iter().map(|i| i.rejected).sum();

    // The same through run(): its Summary counts the same rejected steps.
    let mut again = load(&path);
    let (_, summary) = run(&mut again);
    assert_eq!(summary.steps, infos.len() as u64);
    assert_eq!(summary.rejected_steps, rejected as u64);
    assert!(rejected > 0, "no step was rejected");

    // Step sizes: the smallest step around the jump (a step touching [0.49, 0.51]) against the
    // largest elsewhere; the ratio must be below 1/10.
    let near = infos
        .iter()
        .filter(|i| i.time > 0.49 && i.time - i.step < 0.51)
        .map(|i| i.step)
        .fold(f64::INFINITY, f64::min);
    let far = infos
        .iter()
        .filter(|i| i.time - i.step > 0.6 || i.time < 0.4)
        .map(|i| i.step)
        .fold(0.0, f64::max);
    println!(
        "variable step: {} steps, {rejected} rejected, smallest near 0.5: {near:e} s, largest elsewhere: {far:e} s (ratio {:e})",
        infos.len(),
        near / far
    );
    assert!(near < far / 10.0, "near {near}, far {far}");

    // Reference: a fixed-step run at H = 1e-5, linearly interpolated at the accepted times
    // (interpolation error h^2/8 * max|x''| = 1.25e-11 * 400 = 5e-9). It is a Jacobi run: the
    // Lag holds the Step's y(t_k) over [t_k, t_k + H] and is exact, and the jump lies on the grid,
    // so the reference is the continuous solution at its grid points. (A Gauss-Seidel reference
    // lets the Lag see the jump one step early, an error of H/T = 2e-4 > the tolerance; measured
    // below.) Measured: the max abs error of lag.x over the accepted times, relative to the
    // output range 1, must be <= the tolerance 1e-4.
    let mut reference = load(&path);
    reference.settings.algorithm = Algorithm::Jacobi;
    reference.settings.step_size = 1e-5;
    let (rec, _) = run(&mut reference);
    let (rt, rx) = (column(&rec, "time"), column(&rec, "lag.x"));
    let interpolate = |t: f64| {
        let k = ((t / 1e-5).floor() as usize).min(rt.len() - 2);
        let w = (t - rt[k]) / (rt[k + 1] - rt[k]);
        rx[k] + w * (rx[k + 1] - rx[k])
    };
    // The closed form of the continuous system (the input jumps exactly at t_step).
    let exact = |t: f64| {
        if t < 0.5 {
            0.0
        } else {
            1.0 - (-(t - 0.5) / 0.05).exp()
        }
    };
    let mut err_ref: f64 = 0.0;
    let mut err_exact: f64 = 0.0;
    for (info, x) in infos.iter().zip(&xs) {
        err_ref = err_ref.max((x - interpolate(info.time)).abs());
        err_exact = err_exact.max((x - exact(info.time)).abs());
    }
    let ref_vs_exact = rt
        .iter()
        .zip(&rx)
        .map(|(t, x)| (x - exact(*t)).abs())
        .fold(0.0, f64::max);
    let mut gs_reference = load(&path);
    gs_reference.settings.algorithm = Algorithm::GaussSeidel;
    gs_reference.settings.step_size = 1e-5;
    let (rec, _) = run(&mut gs_reference);
    let gs_vs_exact = column(&rec, "time")
        .iter()
        .zip(&column(&rec, "lag.x"))
        .map(|(t, x)| (x - exact(*t)).abs())
        .fold(0.0, f64::max);
    println!(
        "variable step: max |x - reference| = {err_ref:e}, max |x - exact| = {err_exact:e}; \
         Jacobi reference vs exact {ref_vs_exact:e}, Gauss-Seidel H = 1e-5 vs exact {gs_vs_exact:e}"
    );
    assert!(
        ref_vs_exact < 1e-12,
        "the Jacobi reference is off: {ref_vs_exact}"
    );
    assert!(err_ref <= 1e-4, "error against the reference {err_ref}");
    assert!(
        err_exact <= 1e-4,
        "error against the closed form {err_exact}"
    );
}

// ---------------------------------------------------------------------------------------------
// 3. Integer time base

#[test]
fn integer_time_base_ends_exactly_after_a_million_steps() {
    let fmu = foreign::c_fmu("Dahlquist");
    let mut system = load(&fmu);
    system.set_start("k", "0").unwrap();
    system.settings.step_size = 1e-3;
    system.settings.stop_time = 1000.0;
    system.initialize().unwrap();
    let mut steps = 0u64;
    while !system.finished() {
        // Every doStep returned OK (an FMU refusing a communication point is an Err here).
        let info = system
            .step()
            .unwrap_or_else(|e| panic!("step {steps}: {e}"));
        assert_eq!(info.rejected, 0);
        steps += 1;
    }
    assert_eq!(steps, 1_000_000);
    // Exactly start + 1e6 ticks of 1e-3 s, from integer nanoseconds: 1e12 * 1e-9 == 1000.0.
    assert_eq!(system.time(), 1000.0);
    assert_eq!(system.value("x"), Some(1.0));
    // What a float accumulator would give instead (the test's reason to exist).
    let mut t = 0.0f64;
    for _ in 0..1_000_000 {
        t += 1e-3;
    }
    assert_ne!(
        t, 1000.0,
        "summing floats happens to be exact here: the test proves nothing"
    );
}

// ---------------------------------------------------------------------------------------------
// 4. Multirate

#[test]
fn multirate_lag_steps_once_every_ten_base_steps() {
    let dir = tempfile::tempdir().unwrap();
    // Step at 0.55, between two of the Lag's communication points (0.5 and 0.6).
    let path = system_ssp(
        dir.path(),
        &[
            ("step", "Step", &[("t_step", 0.55)]),
            ("lag", "Lag", &[("T", 0.05)]),
        ],
        &[link("step.y", "lag.u")],
        1.0,
        r#"algorithm="multirate" stepSize="0.01""#,
        r#"<Rate component="lag" factor="10"/>"#,
    );
    let mut system = load(&path);
    let lag = index_of(&system, "lag");
    assert_eq!(system.components[lag].rate, 10);
    let (rec, summary) = run(&mut system);
    assert_eq!(summary.steps, 100);
    // Oracle: the Lag steps exactly over [0.1 j, 0.1 (j + 1)] with its input held at the Step's
    // y(0.1 j) (1 from t_step = 0.55 on, so first at j = 6):
    //   x_{j+1} = u_j + (x_j - u_j) e^{-0.1/T},
    // and its output is read only at its own communication points, so the value recorded at base
    // step i is x_{floor(i/10)}. Tolerance 1e-12 (rounding of exp).
    let decay = (-0.1f64 / 0.05).exp();
    let mut x_at = vec![0.0f64];
    for j in 0..10 {
        let u = if j >= 6 { 1.0 } else { 0.0 };
        let x = x_at[j];
        x_at.push(u + (x - u) * decay);
    }
    let (t, x) = (column(&rec, "time"), column(&rec, "lag.x"));
    assert_eq!(t.len(), 101);
    for (i, (t, x)) in t.iter().zip(&x).enumerate() {
        let expected = x_at[i / 10];
        assert!(
            (x - expected).abs() < 1e-12,
            "t = {t}: lag.x = {x}, multirate closed form {expected}"
        );
    }
    // A Lag stepping every base step would already have risen at 0.56.
    assert!(x_at[6] == 0.0 && x[56] == 0.0);
}

// ---------------------------------------------------------------------------------------------
// 5. Robustness: clear errors, never a panic

#[test]
fn broken_fmus_give_errors_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let good = foreign::c_fmu("Dahlquist");
    let opts = SystemOptions::default();

    // Truncated archive.
    let bytes = std::fs::read(&good).unwrap();
    let truncated = d.join("truncated.fmu");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let e = load_error(&truncated, &opts);
    println!("truncated: {e}");
    assert!(e.contains("truncated.fmu"), "{e}");

    // Zip slip.
    let evil = d.join("evil.fmu");
    rezip(&good, &evil, |name, data| Some((name.to_string(), data)));
    {
        let mut z = zip::ZipWriter::new_append(
            std::fs::OpenOptions::new()
                .read(true)
                .write(true)
                .open(&evil)
                .unwrap(),
        )
        .unwrap();
        z.start_file("../evil", zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(b"pwned").unwrap();
        z.finish().unwrap();
    }
    let e = load_error(&evil, &opts);
    println!("zip slip: {e}");
    assert!(e.contains("evil.fmu") && e.contains("../evil"), "{e}");
    assert!(!d.parent().unwrap().join("evil").exists());

    // No binaries/linux64.
    let nobin = d.join("nobin.fmu");
    rezip(&good, &nobin, |name, data| {
        (!name.starts_with("binaries/linux64")).then(|| (name.to_string(), data))
    });
    let e = load_error(&nobin, &opts);
    println!("missing binary: {e}");
    assert!(
        e.contains("nobin.fmu") && e.contains("binaries/linux64/Dahlquist.so"),
        "{e}"
    );

    // Only a win64 binary.
    let win = d.join("win.fmu");
    rezip(&good, &win, |name, data| {
        let name = name.replace(
            "binaries/linux64/Dahlquist.so",
            "binaries/win64/Dahlquist.dll",
        );
        Some((name, data))
    });
    let e = load_error(&win, &opts);
    println!("wrong platform: {e}");
    assert!(
        e.contains("win.fmu") && e.contains("linux64") && e.contains("win64"),
        "{e}"
    );

    // Malformed modelDescription.xml (a tag left open).
    let bad = edited_fmu("Dahlquist", &d.join("badxml.fmu"), |t| {
        t.replacen("</ModelVariables>", "", 1)
    });
    let e = load_error(&bad, &opts);
    println!("malformed XML: {e}");
    assert!(
        e.contains("badxml.fmu") && e.contains("modelDescription.xml"),
        "{e}"
    );
}

/// A system of one Dahlquist component "plant" (H = 0.1, stop 1) with `params`.
fn plant_ssp(dir: &Path, params: &[(&str, f64)]) -> PathBuf {
    let text = ssd_text(
        &[("plant", "Dahlquist", params)],
        &[],
        1.0,
        r#"algorithm="jacobi" stepSize="0.1""#,
        "",
        &[],
    );
    ssp(
        dir,
        "plant",
        &text,
        &[("Dahlquist", &foreign::c_fmu("Dahlquist"))],
    )
}

#[test]
fn an_fmi2_error_mid_run_names_the_component_and_keeps_the_csv_rows() {
    let dir = tempfile::tempdir().unwrap();
    let path = plant_ssp(dir.path(), &[("failAt", 0.5)]);
    let mut system = load(&path);
    let csv = dir.path().join("out.csv");
    let mut writer = CsvWriter::create(&csv).unwrap();
    let failure = match system.run(&mut [&mut writer as &mut dyn Observer]) {
        Ok(s) => panic!("the run succeeded: {s}"),
        Err(f) => f,
    };
    drop(writer);
    let e = failure.to_string();
    println!("fmi2Error: {e}");
    assert!(e.contains("plant") && e.contains("fmi2DoStep"), "{e}");
    assert!((failure.time - 0.5).abs() < 1e-12, "{}", failure.time);
    // Oracle for the kept rows: t = 0, 0.1, ..., 0.5 with x = 0.9^i (forward Euler, k = 1,
    // fixedStep = H = 0.1), to 1e-12.
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("\"time\",\"plant.x\""));
    let rows: Vec<(f64, f64)> = lines
        .map(|l| {
            let (t, x) = l.split_once(',').unwrap();
            (t.parse().unwrap(), x.parse().unwrap())
        })
        .collect();
    assert_eq!(rows.len(), 6, "{text}");
    for (i, (t, x)) in rows.iter().enumerate() {
        assert!((t - 0.1 * i as f64).abs() < 1e-12 && (x - 0.9f64.powi(i as i32)).abs() < 1e-12);
    }
}

#[test]
fn an_unknown_status_is_an_error_not_undefined_behaviour() {
    let dir = tempfile::tempdir().unwrap();
    let path = plant_ssp(dir.path(), &[("weirdStatusAt", 0.3)]);
    let mut system = load(&path);
    let mut rec = Recorder::default();
    let failure = match system.run(&mut [&mut rec as &mut dyn Observer]) {
        Ok(s) => panic!("the run succeeded: {s}"),
        Err(f) => f,
    };
    let e = failure.to_string();
    println!("status 7: {e}");
    assert!(
        e.contains("plant") && e.contains('7') && e.contains("fmi2DoStep"),
        "{e}"
    );
    assert_eq!(
        rec.time.len(),
        4,
        "rows at 0, 0.1, 0.2, 0.3: {:?}",
        rec.time
    );
}

#[test]
fn bad_connections_and_system_files_give_errors_naming_the_variable() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let opts = SystemOptions::default();
    let fmus = [
        ("Step", foreign::c_fmu("Step")),
        ("Lag", foreign::c_fmu("Lag")),
        ("Mass", foreign::c_fmu("Mass")),
        ("Spring", foreign::c_fmu("Spring")),
    ];
    let fmu_refs: Vec<(&str, &Path)> = fmus.iter().map(|(n, p)| (*n, p.as_path())).collect();
    let all: &[Comp] = &[
        ("step", "Step", &[]),
        ("lag", "Lag", &[]),
        ("mass", "Mass", &[]),
        ("spring", "Spring", &[]),
    ];
    let cases: [(&str, Link, &[&str]); 3] = [
        // A connector declared in the SSD that the FMU lacks.
        (
            "missing",
            link("step.y", "lag.nope"),
            &["lag", "nope", "no variable"],
        ),
        // Input to input.
        (
            "in_in",
            link("lag.u", "mass.F"),
            &["lag.u", "not an output"],
        ),
        // m -> m/s (units from the FMUs' UnitDefinitions).
        (
            "unit",
            link("mass.x", "spring.v"),
            &["mass.x", "spring.v", "unit m cannot be converted to m/s"],
        ),
    ];
    for (name, l, needles) in cases {
        let text = ssd_text(all, &[l], 1.0, "", "", &[]);
        let path = ssp(d, name, &text, &fmu_refs);
        let e = load_error(&path, &opts);
        println!("{name}: {e}");
        assert!(
            e.contains(&format!("{name}.ssp")) || e.contains("SystemStructure.ssd"),
            "{e}"
        );
        for n in needles {
            assert!(e.contains(n), "{name}: {e} lacks {n}");
        }
    }

    // A parameter binding whose .ssv is missing.
    let text = ssd_text(
        &[("lag", "Lag", &[])],
        &[],
        1.0,
        "",
        "",
        &[(
            "lag",
            r#"<ssd:ParameterBindings><ssd:ParameterBinding source="resources/missing.ssv"/></ssd:ParameterBindings>"#,
        )],
    );
    let path = ssp(d, "nossv", &text, &fmu_refs[1..2]);
    let e = load_error(&path, &opts);
    println!("missing .ssv: {e}");
    assert!(e.contains("missing.ssv"), "{e}");

    // --replace of a component the system lacks.
    let text = ssd_text(&[("lag", "Lag", &[])], &[], 1.0, "", "", &[]);
    let path = ssp(d, "replace", &text, &fmu_refs[1..2]);
    let e = load_error(
        &path,
        &SystemOptions {
            replace: vec![("ghost".into(), fmus[0].1.clone())],
            ..Default::default()
        },
    );
    println!("replace: {e}");
    assert!(e.contains("ghost") && e.contains("lag"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// 6. Linear transformation and unit conversion on a connection

#[test]
fn connection_transformations_and_unit_conversions_apply() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // Jacobi at H = 1e-3: the Lag holds u = 2 y(t_k) + 1 over [t_k, t_k + H] and is exact, and
    // y jumps at t_step = 0.5 on the grid, so at the grid points lag.x is the closed form of the
    // continuous system: 1 - e^{-t/T} before 0.5, 3 + (x(0.5) - 3) e^{-(t-0.5)/T} after.
    // Tolerance 1e-12.
    let mut l = link("step.y", "lag.u");
    l.transformation = Some((2.0, 1.0));
    let path = system_ssp(
        d,
        &[("step", "Step", &[]), ("lag", "Lag", &[])],
        &[l],
        1.0,
        r#"algorithm="jacobi" stepSize="1e-3""#,
        "",
    );
    let mut system = load(&path);
    let (rec, _) = run(&mut system);
    let (t, x) = (column(&rec, "time"), column(&rec, "lag.x"));
    let x_half = 1.0 - (-0.5f64 / 0.05).exp();
    for (t, x) in t.iter().zip(&x) {
        let expected = if *t < 0.5 - 1e-9 {
            1.0 - (-t / 0.05).exp()
        } else {
            3.0 + (x_half - 3.0) * (-(t - 0.5) / 0.05).exp()
        };
        assert!((x - expected).abs() < 1e-12, "t = {t}: {x} vs {expected}");
    }
    assert!((x.last().unwrap() - 3.0).abs() < 1e-4);

    // Unit conversion: the Step's y declared in m, the Lag's u and x in mm (a copy of each FMU
    // with an edited modelDescription.xml): the connection multiplies by 1000, and the
    // transformation (in the end connector's unit) comes after: u = 1000 y + 5 mm.
    let step_m = edited_fmu("Step", &d.join("StepM.fmu"), |t| {
        t.replace(
            "<Unit name=\"s\">",
            "<Unit name=\"m\"><BaseUnit m=\"1\"/></Unit>\n    <Unit name=\"s\">",
        )
        .replacen("<Real/>", "<Real unit=\"m\"/>", 1)
    });
    let lag_mm = edited_fmu("Lag", &d.join("LagMm.fmu"), |t| {
        t.replace(
            "<Unit name=\"s\">",
            "<Unit name=\"mm\"><BaseUnit m=\"1\" factor=\"0.001\"/></Unit>\n    <Unit name=\"s\">",
        )
        .replace("<Real start=\"0\"/>", "<Real start=\"0\" unit=\"mm\"/>")
    });
    let mut l = link("step.y", "lag.u");
    l.transformation = Some((1.0, 5.0));
    let text = ssd_text(
        &[("step", "StepM", &[]), ("lag", "LagMm", &[])],
        &[l],
        1.0,
        r#"algorithm="jacobi" stepSize="1e-3""#,
        "",
        &[],
    );
    let path = ssp(d, "units", &text, &[("StepM", &step_m), ("LagMm", &lag_mm)]);
    let mut system = load(&path);
    let c = &system.connections[0];
    println!(
        "m -> mm with offset 5: factor {}, offset {}",
        c.factor, c.offset
    );
    assert!((c.factor - 1000.0).abs() < 1e-9 && (c.offset - 5.0).abs() < 1e-9);
    let (rec, _) = run(&mut system);
    let x = column(&rec, "lag.x");
    // Before the step u = 5, after it 1005: x(0.5) = 5 (1 - e^{-10}), x(1) = 1005 + (x(0.5) -
    // 1005) e^{-10}; tolerance 1e-9 relative.
    let x_half = 5.0 * (1.0 - (-10.0f64).exp());
    let x_end = 1005.0 + (x_half - 1005.0) * (-10.0f64).exp();
    assert!((x[500] - x_half).abs() < 1e-9 * 5.0, "{}", x[500]);
    assert!((x[1000] - x_end).abs() < 1e-9 * 1005.0, "{}", x[1000]);
}

// ---------------------------------------------------------------------------------------------
// 7. Algebraic loops and the Gauss-Seidel order, from the declared dependencies

/// A copy of the C Lag in `dir` whose modelDescription declares x to depend directly on u
/// (index 3): a feedthrough component without Python.
fn through_lag(dir: &Path) -> PathBuf {
    edited_fmu("Lag", &dir.join("Through.fmu"), |t| {
        let start = t.find("<Outputs>").unwrap();
        let end = t.find("</Outputs>").unwrap();
        let edited = t[start..end]
            .replacen("dependencies=\"1\"", "dependencies=\"1 3\"", 1)
            .replacen(
                "dependenciesKind=\"dependent\"",
                "dependenciesKind=\"dependent dependent\"",
                1,
            );
        format!("{}{edited}{}", &t[..start], &t[end..])
    })
}

#[test]
fn algebraic_loops_are_reported_from_declared_feedthrough() {
    // The pythonfmu PIController (y depends on u_m) would need libpython preloaded; a copy of the
    // C Lag whose modelDescription declares x to depend directly on u (index 3) gives the same
    // declared structure without Python.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let through = through_lag(d);
    let refs: [(&str, &Path); 2] = [("Through", &through), ("Lag", &foreign::c_fmu("Lag"))];

    // a <-> b, both with feedthrough: one loop, naming both connections.
    let text = ssd_text(
        &[("a", "Through", &[]), ("b", "Through", &[])],
        &[link("a.x", "b.u"), link("b.x", "a.u")],
        1.0,
        "",
        "",
        &[],
    );
    let system = load(&ssp(d, "loop", &text, &refs));
    println!("loops: {:?}", system.algebraic_loops);
    assert_eq!(
        system.algebraic_loops.len(),
        1,
        "{:?}",
        system.algebraic_loops
    );
    let lp = system.algebraic_loops[0].join(", ");
    assert!(
        lp.contains("a.x -> b.u") && lp.contains("b.x -> a.u"),
        "{lp}"
    );
    assert!(system.warnings.iter().any(|w| w.contains("algebraic loop")));

    // The same cycle through a plain Lag (no feedthrough) is no loop, and Gauss-Seidel computes
    // the plain Lag's output before the feedthrough component that needs it, whatever the file
    // order.
    let text = ssd_text(
        &[("a", "Through", &[]), ("b", "Lag", &[])],
        &[link("a.x", "b.u"), link("b.x", "a.u")],
        1.0,
        "",
        "",
        &[],
    );
    let system = load(&ssp(d, "noloop", &text, &refs));
    assert!(
        system.algebraic_loops.is_empty(),
        "{:?}",
        system.algebraic_loops
    );
    assert_eq!(system.order, [1, 0]);
}

#[test]
fn feedthrough_to_an_output_nobody_reads_closes_no_loop() {
    // A Mass whose modelDescription declares v to depend directly on its input F (index 5), in a
    // cycle with the feedthrough Lag through x: the cycle closes through Mass.x, which does not
    // depend on F, so there is no loop and the Mass (a body: force input) goes first. Once
    // Mass.v also feeds a connection, the same cycle is an algebraic loop.
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mass_v = edited_fmu("Mass", &d.join("MassV.fmu"), |t| {
        t.replacen(
            "<Unknown index=\"3\" dependencies=\"3\" dependenciesKind=\"dependent\"/>",
            "<Unknown index=\"3\" dependencies=\"3 5\" dependenciesKind=\"dependent dependent\"/>",
            1,
        )
    });
    let through = through_lag(d);
    let refs: [(&str, &Path); 3] = [
        ("MassV", &mass_v),
        ("Through", &through),
        ("Lag", &foreign::c_fmu("Lag")),
    ];
    let text = ssd_text(
        &[("lag", "Through", &[]), ("mass", "MassV", &[])],
        &[link("mass.x", "lag.u"), link("lag.x", "mass.F")],
        1.0,
        "",
        "",
        &[],
    );
    let system = load(&ssp(d, "unread", &text, &refs));
    assert!(
        system.algebraic_loops.is_empty(),
        "{:?}",
        system.algebraic_loops
    );
    assert_eq!(system.order, [1, 0], "the mass first");
    let text = ssd_text(
        &[
            ("lag", "Through", &[]),
            ("mass", "MassV", &[]),
            ("probe", "Lag", &[]),
        ],
        &[
            link("mass.x", "lag.u"),
            link("lag.x", "mass.F"),
            link("mass.v", "probe.u"),
        ],
        1.0,
        "",
        "",
        &[],
    );
    let system = load(&ssp(d, "read", &text, &refs));
    assert_eq!(
        system.algebraic_loops.len(),
        1,
        "{:?}",
        system.algebraic_loops
    );
    let lp = system.algebraic_loops[0].join(", ");
    assert!(
        lp.contains("mass.x -> lag.u") && lp.contains("lag.x -> mass.F"),
        "{lp}"
    );
}

// ---------------------------------------------------------------------------------------------
// 8. Model Exchange FMUs stepped by exosim's integrator

#[test]
fn model_exchange_dahlquist_and_bouncing_ball() {
    let me = SystemOptions {
        prefer_model_exchange: true,
        ..Default::default()
    };
    // Dahlquist x' = -x, x(0) = 1: x(1) = e^{-1} within 1e-6 relative.
    let mut system = load_with(&foreign::c_fmu("Dahlquist"), &me);
    assert_eq!(
        system.components[0].interface,
        exosim::import::Interface::ModelExchange
    );
    system.settings.stop_time = 1.0;
    run(&mut system);
    let x = system.value("x").unwrap();
    println!(
        "ME Dahlquist: x(1) = {x}, relative error {:e}",
        x / (-1.0f64).exp() - 1.0
    );
    assert!((x / (-1.0f64).exp() - 1.0).abs() < 1e-6, "{x}");

    // Bouncing ball h(0) = 1, v(0) = 0, g = 9.81, e = 0.7: first bounce at t_b = sqrt(2/g).
    // Stepping to t = 0.46 (just past it), the state after the bounce determines t_b exactly:
    // v(t) = e g t_b - g (t - t_b), so t_b = (t + v/g) / (1 + e). Tolerance 1e-6 s.
    let mut system = load_with(&foreign::c_fmu("BouncingBall"), &me);
    system.settings.step_size = 1e-3;
    system.settings.stop_time = 0.46;
    run(&mut system);
    let (g, e) = (9.81, 0.7);
    let v = system.value("v").unwrap();
    let h = system.value("h").unwrap();
    let t = system.time();
    let t_b = (t + v / g) / (1.0 + e);
    let exact = (2.0 / g).sqrt();
    println!("ME BouncingBall: first bounce at {t_b} s (exact {exact}), h({t}) = {h}");
    assert!((t_b - exact).abs() < 1e-6, "{t_b} vs {exact}");
    let dt = t - exact;
    let h_exact = e * g * exact * dt - g * dt * dt / 2.0;
    assert!((h - h_exact).abs() < 1e-6, "h = {h}, expected {h_exact}");
}

/// `--replace` reports every connector the new FMU lacks by exact (component, connector), also an
/// unconnected one declared in the system file, and keeps what matches. System: src (Lag) and
/// dst (Lag) in a loop, src declaring an extra, unconnected connector "e" that Lag lacks (a load
/// warning). Replacing src by Dahlquist (output x, no input u, no e) keeps src.x -> dst.u, drops
/// dst.x -> src.u, and must report src.e although "e" occurs in the earlier missing message
/// (a substring test took it for reported).
#[test]
fn replacement_reports_missing_connectors_by_exact_name() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let text = ssd_text(
        &[("src", "Lag", &[]), ("dst", "Lag", &[])],
        &[link("src.x", "dst.u"), link("dst.x", "src.u")],
        0.1,
        "",
        "",
        &[(
            "src",
            r#"<ssd:Connectors><ssd:Connector name="e" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>"#,
        )],
    )
    // ssd_text writes one Connectors element per component: merge the spliced one into it.
    .replace("</ssd:Connectors>\n<ssd:Connectors>", "");
    let lag = foreign::c_fmu("Lag");
    let path = ssp(d, "swap", &text, &[("Lag", lag.as_path())]);
    let plain = load(&path);
    assert!(
        plain
            .warnings
            .iter()
            .any(|w| w.contains("\"src\"") && w.contains("\"e\"")),
        "no warning for the undeclared connector: {:?}",
        plain.warnings
    );
    let options = SystemOptions {
        replace: vec![("src".into(), foreign::c_fmu("Dahlquist"))],
        ..Default::default()
    };
    let system = master::load(&path, &options).unwrap();
    let r = &system.replacements[0];
    println!("{r}");
    assert_eq!(r.kept, vec!["src.x -> dst.u".to_string()]);
    assert!(
        r.missing.iter().any(|m| m.starts_with("dst.x -> src.u")),
        "{r}"
    );
    assert!(
        r.missing.iter().any(|m| m.starts_with("src.e ")),
        "src.e not reported: {r}"
    );
    assert!(!r.is_clean());
    assert_eq!(system.connections.len(), 1);
}

/// Model Exchange and Co-Simulation components in one system: Step (CS only) -> Lag, the Lag
/// once as CS and once as ME (integrated by exosim). With inputs held over each step both are
/// the same exact recurrence, so the ME trajectory must match the CS one within the ME
/// integrator's tolerance (1e-2 x the system tolerance 1e-6: asserted 1e-6 absolute on a range
/// of 1). Then the ME Lag under the variable-step algorithm, which rolls it back: it meets its
/// tolerance 1e-4 against the closed form 1 - exp(-(t - 0.5)/T) at every accepted time after
/// the jump's step, and rejects steps.
#[test]
fn model_exchange_and_co_simulation_components_mix_also_under_rollback() {
    let dir = tempfile::tempdir().unwrap();
    let comps: &[Comp] = &[
        ("step", "Step", &[("t_step", 0.5)]),
        ("lag", "Lag", &[("T", 0.05)]),
    ];
    let fixed = system_ssp(
        dir.path(),
        comps,
        &[link("step.y", "lag.u")],
        1.0,
        r#"algorithm="jacobi""#,
        "",
    );
    let me = SystemOptions {
        prefer_model_exchange: true,
        ..Default::default()
    };
    let mut cs_system = load(&fixed);
    let mut me_system = load_with(&fixed, &me);
    assert_eq!(
        me_system.components[1].interface,
        exosim::import::Interface::ModelExchange
    );
    assert_eq!(
        me_system.components[0].interface,
        exosim::import::Interface::CoSimulation
    );
    let (cs, _) = run(&mut cs_system);
    let (me_rec, _) = run(&mut me_system);
    let (a, b) = (column(&cs, "lag.x"), column(&me_rec, "lag.x"));
    assert_eq!(a.len(), b.len());
    let diff = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    println!("ME vs CS Lag, Jacobi H = 1 ms: max |dx| = {diff:.2e}");
    assert!(diff < 1e-6, "ME and CS differ by {diff}");
    assert!(a.last().unwrap() > &0.99);

    let variable = system_ssp(
        dir.path(),
        comps,
        &[link("step.y", "lag.u")],
        1.0,
        r#"algorithm="variable" tolerance="1e-4" stepSize="1e-3" maxStep="0.05""#,
        "",
    );
    let mut system = load_with(&variable, &me);
    let mut rejected = 0;
    let mut worst: f64 = 0.0;
    let mut last_time = 0.0;
    while !system.finished() {
        let info = system.step().unwrap_or_else(|e| panic!("{e}"));
        rejected += info.rejected;
        let x = system.value("lag.x").unwrap();
        // Skip the step that contains the jump (its held input is Jacobi's one-step delay).
        if last_time > 0.5 {
            let exact = 1.0 - (-(info.time - 0.5) / 0.05f64).exp();
            worst = worst.max((x - exact).abs());
        } else if info.time <= 0.5 {
            assert!(x.abs() < 1e-12, "x = {x} before the jump");
        }
        last_time = info.time;
    }
    println!("ME Lag, variable step: {rejected} rejected, max error after the jump {worst:.2e}");
    assert!(rejected > 0);
    assert!(worst <= 1e-4, "error {worst} above the tolerance");
}

/// A component that asks to end the simulation (fmi2DoStep returns fmi2Discard and
/// fmi2GetBooleanStatus(fmi2Terminated) is true: Dahlquist's terminateAt = 0.3) ends the run
/// cleanly there, with every algorithm: Ok, rows up to t = 0.3 (x = 0.9^i, to 1e-12), and
/// System::terminated names the component. A discard without the request stays an error.
#[test]
fn a_component_asking_to_terminate_ends_the_run_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let path = plant_ssp(dir.path(), &[("terminateAt", 0.3)]);
    for algorithm in [
        Algorithm::Jacobi,
        Algorithm::GaussSeidel,
        Algorithm::Iterative { theta: 0.5 },
    ] {
        let mut system = load(&path);
        system.settings.algorithm = algorithm;
        let (rec, summary) = run(&mut system);
        let why = system
            .terminated()
            .unwrap_or_else(|| panic!("{algorithm:?}: not terminated"));
        assert!(why.contains("plant") && why.contains("0.3"), "{why}");
        assert_eq!(summary.steps, 3, "{algorithm:?}");
        let x = column(&rec, "plant.x");
        assert_eq!(x.len(), 4);
        for (i, xi) in x.iter().enumerate() {
            assert!(
                (xi - 0.9f64.powi(i as i32)).abs() < 1e-12,
                "{algorithm:?}: {x:?}"
            );
        }
    }
}
