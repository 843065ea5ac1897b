//! `exosim`: build the FMUs (and, later, run exoskeleton systems).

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
    },
    /// List the FMUs and their interfaces.
    List {
        /// Print the Markdown interface table of each FMU.
        #[arg(long)]
        tables: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Cmd::Pack { models, out, check } => {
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
            match exosim_cli::pack(&specs, &out, check) {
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
