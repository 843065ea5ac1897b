//! `Fragile`, a test FMU: der(x) = -k x, which panics when its input `trigger` exceeds 10 (a
//! stand-in for a model bug) and returns NaN below -10 (a model leaving its domain). Above 50 it
//! unwinds with `resume_unwind` instead, which skips the panic hook; above 100 it catches a panic
//! of its own (and goes on), and above 1000 then unwinds with `resume_unwind`. It checks the
//! adapter's panic guard and panic hook in process (`tests/panic_guard.rs`,
//! `tests/panic_hook.rs`) and through the C ABI of its Linux and Windows binaries
//! (`tests/crosscheck/test_platforms.py`). Not shipped.

use exosim::model::{Model, ModelInfo};
use exosim::ModelInterface;
use serde::{Deserialize, Serialize};

/// The decay with a planted panic. No analytic Jacobian.
#[derive(ModelInterface, Clone, Serialize, Deserialize)]
pub struct Fragile {
    #[var(
        causality = "parameter",
        unit = "1/s",
        start = 1.0,
        min = 0.0,
        description = "decay rate"
    )]
    k: f64,
    #[var(
        causality = "input",
        unit = "1",
        start = 0.0,
        description = "panics above 10, NaN derivative below -10; above 50 unwinds past the panic hook, above 100 catches a panic of its own, above 1000 then unwinds past the hook"
    )]
    trigger: f64,
    #[var(
        state,
        unit = "1",
        start = 1.0,
        initial = "exact",
        description = "the state"
    )]
    x: f64,
}

/// The planted panic's thresholds lie beyond the values the packer's dependency probe samples
/// (within twice the nominal 1 of the start 0).
impl Model for Fragile {
    const INFO: ModelInfo = ModelInfo {
        name: "Fragile",
        description: "test model: a decay that panics when trigger > 10",
        equations: &["der(x) = -k*x"],
        default_experiment: (0.0, 1.0, 0.1),
    };
    fn derivatives(&self, _t: f64, dx: &mut [f64]) {
        let past_the_hook = || std::panic::resume_unwind(Box::new("resumed past the hook"));
        if self.trigger > 100.0 {
            let caught = std::panic::catch_unwind(|| panic!("caught by the model"));
            assert!(caught.is_err());
            if self.trigger > 1000.0 {
                past_the_hook();
            }
        } else if self.trigger > 50.0 {
            past_the_hook();
        } else {
            assert!(
                self.trigger <= 10.0,
                "trigger = {} went above 10",
                self.trigger
            );
        }
        dx[0] = if self.trigger < -10.0 {
            f64::NAN
        } else {
            -self.k * self.x
        };
    }
    fn calculate(&mut self, _t: f64) {}
}

#[cfg(feature = "fmu")]
exosim::export_fmi2!(Fragile);
