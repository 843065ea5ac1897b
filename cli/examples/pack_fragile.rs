//! Packs the test FMU `Fragile` (tests/fmus/fragile: a decay that panics on purpose) with the same
//! packer as `exosim pack`: `cargo run --release -p exosim-cli --example pack_fragile -- <out dir>
//! [platforms]` writes `<out dir>/Fragile.fmu` (platforms default: linux64,win64).

use std::path::PathBuf;
use std::process::ExitCode;

use exosim::pack::FmuSpec;
use exosim_cli::Platform;

const FRAGILE: FmuSpec = FmuSpec::of::<fragile_fmu::Fragile>("fragile_fmu");

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let Some(out) = args.next().map(PathBuf::from) else {
        eprintln!("usage: pack_fragile <out dir> [platforms]");
        return ExitCode::from(2);
    };
    let packed = Platform::parse_list(&args.next().unwrap_or_else(Platform::default_list))
        .and_then(|platforms| exosim_cli::package(&[&FRAGILE], &out, &platforms));
    match packed {
        Ok(paths) => {
            for p in paths {
                println!("wrote {}", p.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("pack_fragile: {e}");
            ExitCode::FAILURE
        }
    }
}
