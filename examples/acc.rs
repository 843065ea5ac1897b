use exosim::model::{solver::{self, Method}, ModelInterface};
use pid_controller::PidController as Pid;
fn main() {
    for method in [Method::Esdirk34, Method::TrBdf2, Method::Bdf] {
    for h in [1e-3, 1e-2] {
        for rtol in [1e-7, 1e-8, 1e-9] {
            let mut m = Pid::default();
            m.set_real(Pid::VR_U_M, 1.0);
            let mut t = 0.0; let mut fs = 0.0; let mut steps = 0;
            for _ in 0..((0.05 / h) as usize) {
                let r = solver::integrate_with(method, &mut m, t, t + h, rtol, fs).unwrap();
                fs = r.last_step; steps += r.steps; t += h;
            }
            let exact = -(1.0 - (-100.0f64 * t).exp());
            println!("{method:?} h {h:e} rtol {rtol:e}: x_d err {:e} steps {steps}", m.x_d - exact);
        }
    }}
}
