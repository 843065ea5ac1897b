//! `exosim`: build the FMUs, inspect FMUs, and simulate systems and single FMUs.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "exosim",
    version,
    about = "FMI co-simulation components for exoskeleton design"
)]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Build FMUs into <out>/<Model>.fmu and refresh modelDescription/<Model>.xml.
    Pack {
        /// Models (or crate names) to pack; all when none is given.
        models: Vec<String>,
        /// Output folder.
        #[arg(long, default_value = "dist")]
        out: PathBuf,
        /// Fail instead of rewriting a stale checked-in modelDescription/<Model>.xml (CI).
        #[arg(long)]
        check: bool,
        /// Platforms to build binaries for, comma-separated: linux64, win64 (win64 needs
        /// `rustup target add x86_64-pc-windows-gnu` and mingw-w64) [default: linux64,win64].
        #[arg(long)]
        platforms: Option<String>,
    },
    /// List the FMUs and their interfaces.
    List {
        /// Print the Markdown interface table of each FMU.
        #[arg(long)]
        tables: bool,
    },
    /// Simulate a system (.ssp, .ssd) or a single FMU (.fmu).
    Run(Box<RunArgs>),
    /// Run the trunk-support exoskeleton of seed 004 and print its hip torques with and without
    /// the exoskeleton (writes a CSV and a PNG plot).
    Demo {
        /// The packed system (`exosim pack` writes it).
        #[arg(long, default_value = "dist/trunk_support.ssp")]
        system: PathBuf,
        /// Folder for trunk_support.csv and trunk_support.png.
        #[arg(long, default_value = "results")]
        out: PathBuf,
        /// Communication step [s] (default: the system's, 1 ms).
        #[arg(long)]
        step: Option<f64>,
        /// jacobi, gauss-seidel (the system's default), iterative, variable or multirate.
        #[arg(long)]
        algorithm: Option<String>,
    },
    /// Print an FMU's model information and variables (like `fmpy info`).
    Info {
        /// The FMU (.fmu or extracted folder).
        fmu: PathBuf,
    },
}

#[derive(clap::Args)]
struct RunArgs {
    /// The system (.ssp or .ssd) or FMU (.fmu) to simulate.
    path: PathBuf,
    /// Start time [s] (default: the file's DefaultExperiment, else 0).
    #[arg(long)]
    start: Option<f64>,
    /// Stop time [s] (default: the file's DefaultExperiment, else 1).
    #[arg(long)]
    stop: Option<f64>,
    /// Communication step [s] (default: the master settings or DefaultExperiment, else 1e-3).
    #[arg(long)]
    step: Option<f64>,
    /// jacobi, gauss-seidel, iterative, variable or multirate.
    #[arg(long)]
    algorithm: Option<String>,
    /// Relative tolerance (iterations, error control, FMU integrators).
    #[arg(long)]
    tolerance: Option<f64>,
    /// Coupling of the iterative algorithm: hold (the mean of the step's end values) or hermite
    /// (cubic inputs from output derivatives, for FMUs that take input derivatives up to order 3).
    #[arg(long)]
    coupling: Option<String>,
    /// Start value, `component.variable=value` (`variable=value` for a single FMU); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Replace a component by another FMU, `component=Other.fmu`; repeatable.
    #[arg(long, value_name = "COMPONENT=FMU")]
    replace: Vec<String>,
    /// Print the load report (connections, replacement compatibility) and stop.
    #[arg(long)]
    dry_run: bool,
    /// Write the results as CSV (time first, quoted names).
    #[arg(long)]
    output: Option<PathBuf>,
    /// Plot the recorded variables (.png or .svg).
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Variables to record, comma-separated patterns (`*` wildcard); default: every output.
    #[arg(long)]
    vars: Option<String>,
    /// Load this library with RTLD_GLOBAL first (e.g. libpython for pythonfmu FMUs); repeatable.
    #[arg(long)]
    preload: Vec<PathBuf>,
    /// Load the FMU binaries with RTLD_GLOBAL.
    #[arg(long)]
    global: bool,
    /// Print every FMU log message.
    #[arg(long)]
    log: bool,
    /// Use the Model Exchange interface of FMUs that offer both (exosim integrates them).
    #[arg(long)]
    model_exchange: bool,
}

fn split_pair(text: &str, what: &str) -> Result<(String, String), String> {
    match text.split_once('=') {
        Some((a, b)) if !a.is_empty() => Ok((a.trim().to_string(), b.trim().to_string())),
        _ => Err(format!("{what} \"{text}\": expected NAME=VALUE")),
    }
}

fn run(args: RunArgs) -> Result<(), (u8, String)> {
    use exosim::master::{self, Algorithm, Observer, SystemOptions};
    let usage = |e: String| (2u8, e);
    let mut options = SystemOptions {
        echo_log: args.log,
        prefer_model_exchange: args.model_exchange,
        ..Default::default()
    };
    options.load.global = args.global;
    options.load.preload = args.preload.clone();
    for r in &args.replace {
        let (c, p) = split_pair(r, "--replace").map_err(usage)?;
        options.replace.push((c, PathBuf::from(p)));
    }
    let mut system = master::load(&args.path, &options).map_err(|e| usage(e.to_string()))?;
    for w in &system.warnings {
        eprintln!("warning: {w}");
    }
    for r in &system.replacements {
        eprint!("{r}");
    }
    let s = &mut system.settings;
    if let Some(t) = args.start {
        s.start_time = t;
    }
    if let Some(t) = args.stop {
        s.stop_time = t;
    }
    if let Some(h) = args.step {
        s.step_size = h;
    }
    if let Some(t) = args.tolerance {
        s.tolerance = t;
    }
    if let Some(a) = &args.algorithm {
        s.algorithm = Algorithm::parse(a).map_err(|e| usage(e.to_string()))?;
    }
    match args.coupling.as_deref() {
        None => {}
        Some("hold") => s.hermite_coupling = false,
        Some("hermite") => s.hermite_coupling = true,
        Some(other) => {
            return Err(usage(format!(
                "--coupling {other}: known couplings are hold and hermite"
            )))
        }
    }
    for item in &args.set {
        let (name, value) = split_pair(item, "--set").map_err(usage)?;
        system
            .set_start(&name, &value)
            .map_err(|e| usage(e.to_string()))?;
    }
    if let Some(v) = &args.vars {
        let patterns: Vec<String> = v.split(',').map(|p| p.trim().to_string()).collect();
        system.record(&patterns).map_err(|e| usage(e.to_string()))?;
    }
    let order: Vec<&str> = system
        .order
        .iter()
        .map(|&i| system.components[i].name.as_str())
        .collect();
    eprintln!(
        "{}: {} component(s), {} connection(s); {} from {} s to {} s, step {} s{}",
        system.name,
        system.components.len(),
        system.connections.len(),
        system.settings.algorithm.name(),
        system.settings.start_time,
        system.settings.stop_time,
        system.settings.step_size,
        if system.components.len() > 1 {
            format!(", order {}", order.join(" -> "))
        } else {
            String::new()
        }
    );
    system.check_settings().map_err(|e| usage(e.to_string()))?;
    let load_warnings = system.warnings.len();
    if args.dry_run {
        for c in &system.connections {
            println!(
                "{}.{} -> {}.{}{}",
                system.components[c.from].name,
                c.from_var,
                system.components[c.to].name,
                c.to_var,
                if c.factor != 1.0 || c.offset != 0.0 {
                    format!(" (x {} + {})", c.factor, c.offset)
                } else {
                    String::new()
                }
            );
        }
        return Ok(());
    }
    let mut csv = match &args.output {
        Some(p) => Some(master::CsvWriter::create(p).map_err(|e| usage(e.to_string()))?),
        None => None,
    };
    let mut recorder = master::Recorder::default();
    let mut progress = master::Progress::new(system.settings.start_time, system.settings.stop_time);
    let mut observers: Vec<&mut dyn Observer> = vec![&mut progress];
    if let Some(c) = csv.as_mut() {
        observers.push(c);
    }
    if args.plot.is_some() || args.output.is_none() {
        observers.push(&mut recorder);
    }
    let result = system.run(&mut observers);
    drop(observers);
    progress.finish();
    report_run_warnings(&mut system, load_warnings);
    let plot = |recorder: &master::Recorder| -> Result<(), (u8, String)> {
        if let Some(p) = &args.plot {
            master::observer::plot(recorder, &[], p, &system.name).map_err(|e| (1, e))?;
            eprintln!("plot: {}", p.display());
        }
        Ok(())
    };
    match result {
        Ok(summary) => {
            plot(&recorder)?;
            if args.output.is_none() && args.plot.is_none() {
                print_last(&recorder);
            }
            if let Some(p) = &args.output {
                eprintln!("results: {}", p.display());
            }
            if let Some(why) = system.terminated() {
                eprintln!("ended early: {why}");
            }
            eprintln!("{summary}");
            Ok(())
        }
        Err(failure) => {
            let _ = plot(&recorder);
            Err((1, failure.to_string()))
        }
    }
}

/// Prints the warnings the master raised during the run and a count and the last message of
/// each component's FMU warnings (status Warning and worse).
fn report_run_warnings(system: &mut exosim::master::System, already_printed: usize) {
    for w in system.warnings.iter().skip(already_printed) {
        eprintln!("warning: {w}");
    }
    if system.warnings_dropped() > 0 {
        eprintln!("warning: ... and {} more", system.warnings_dropped());
    }
    for c in &mut system.components {
        let records: Vec<_> = c
            .slave_records()
            .into_iter()
            .filter(|r| r.status >= 1)
            .collect();
        if let Some(last) = records.last() {
            eprintln!(
                "warning: {} logged {} warning(s) or error(s); the last: {}",
                c.name,
                records.len(),
                last.message
            );
        }
    }
}

/// Prints the last recorded row as `name = value` lines.
fn print_last(recorder: &exosim::master::Recorder) {
    if let Some(last) = recorder.rows.last() {
        println!("t = {}", recorder.time.last().copied().unwrap_or(f64::NAN));
        for (n, v) in recorder.names.iter().zip(last) {
            println!("{n} = {v}");
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Cmd::Pack {
            models,
            out,
            check,
            platforms,
        } => {
            let platforms = platforms.unwrap_or_else(exosim_cli::Platform::default_list);
            let platforms = match exosim_cli::Platform::parse_list(&platforms) {
                Ok(p) => p,
                Err(e) => {
                    eprintln!("exosim pack: {e}");
                    return ExitCode::from(2);
                }
            };
            let specs: Vec<_> = if models.is_empty() {
                exosim_cli::FMUS.iter().collect()
            } else {
                let mut v = Vec::new();
                for m in &models {
                    match exosim_cli::find(m) {
                        Some(s) => v.push(s),
                        None => {
                            let known: Vec<_> =
                                exosim_cli::FMUS.iter().map(|s| s.model_name).collect();
                            eprintln!(
                                "exosim pack: unknown FMU \"{m}\" (known: {})",
                                known.join(", ")
                            );
                            return ExitCode::from(2);
                        }
                    }
                }
                v
            };
            let all = models.is_empty();
            let names: Vec<_> = platforms.iter().map(|p| p.name()).collect();
            println!("platforms: {}", names.join(", "));
            let packed = exosim_cli::pack(&specs, &out, check, &platforms).and_then(|mut paths| {
                if all {
                    paths.extend(exosim_cli::pack_systems(&out)?);
                }
                Ok(paths)
            });
            match packed {
                Ok(paths) => {
                    for p in paths {
                        println!("wrote {}", p.display());
                    }
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("exosim pack: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Cmd::Run(args) => match run(*args) {
            Ok(()) => ExitCode::SUCCESS,
            Err((code, e)) => {
                eprintln!("exosim run: {e}");
                ExitCode::from(code)
            }
        },
        Cmd::Demo {
            system,
            out,
            step,
            algorithm,
        } => {
            let algorithm = match algorithm.as_deref().map(exosim::master::Algorithm::parse) {
                Some(Err(e)) => {
                    eprintln!("exosim demo: {e}");
                    return ExitCode::from(2);
                }
                Some(Ok(a)) => Some(a),
                None => None,
            };
            if !system.exists() {
                eprintln!(
                    "exosim demo: {} does not exist: run `exosim pack` (or `bash ci/main.sh`) first",
                    system.display()
                );
                return ExitCode::from(2);
            }
            let result = exosim_cli::demo::run_trunk_support(&system, &out, |s| {
                if let Some(h) = step {
                    s.step_size = h;
                }
                if let Some(a) = algorithm {
                    s.algorithm = a;
                }
            });
            match result {
                Ok(figures) => {
                    print!("{}", figures.report());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("exosim demo: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Cmd::Info { fmu } => match exosim::import::read_model_description(&fmu) {
            Ok(f) => {
                print!("{}", f.info_text());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("exosim info: {e}");
                ExitCode::from(2)
            }
        },
        Cmd::List { tables } => {
            for spec in exosim_cli::FMUS {
                println!("{} (crate {})", spec.model_name, spec.crate_name);
                if tables {
                    println!("\n{}", (spec.interface_table)());
                }
            }
            ExitCode::SUCCESS
        }
    }
}
