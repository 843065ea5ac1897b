use exosim::model::Model;
use human_body::HumanBody;
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|s| s.parse().unwrap())
        .collect();
    let (qa0, qk0, qh0, qa1, qk1, qh1) = (a[0], a[1], a[2], a[3], a[4], a[5]);
    let mut b = HumanBody::default();
    (b.body_mass, b.height, b.segment_table) = (80.0, 1.75, 3);
    b.leg_count = std::env::var("LEGS")
        .ok()
        .map(|v| v.parse().unwrap())
        .unwrap_or(2);
    for (j, q0, q1) in [(0, qa0, qa1), (1, qk0, qk1), (2, qh0, qh1)] {
        let (q0, amp) = (q0.to_radians(), (q1 - q0).to_radians());
        match j {
            0 => {
                b.ankle_law = 3;
                b.ankle_q0 = q0;
                b.ankle_amplitude = amp;
                b.ankle_t_rise = 1.0;
                b.ankle_t_hold = 100.0;
            }
            1 => {
                b.knee_law = 3;
                b.knee_q0 = q0;
                b.knee_amplitude = amp;
                b.knee_t_rise = 1.0;
                b.knee_t_hold = 100.0;
            }
            _ => {
                b.hip_law = 3;
                b.hip_q0 = q0;
                b.hip_amplitude = amp;
                b.hip_t_rise = 1.0;
                b.hip_t_hold = 100.0;
            }
        }
    }
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .map(|v| v.parse().unwrap())
            .unwrap_or(d)
    };
    b.hat_c_given = env("HATC", 0.0);
    b.hat_i_given = env("HATI", 0.0);
    b.knee_act_upper_x = env("KUX", b.knee_act_upper_x);
    b.knee_act_upper_y = env("KUY", b.knee_act_upper_y);
    b.knee_act_lower_x = env("KLX", b.knee_act_lower_x);
    b.knee_act_lower_y = env("KLY", b.knee_act_lower_y);
    b.hip_act_upper_x = env("HUX", b.hip_act_upper_x);
    b.hip_act_upper_y = env("HUY", b.hip_act_upper_y);
    b.hip_act_lower_x = env("HLX", b.hip_act_lower_x);
    b.hip_act_lower_y = env("HLY", b.hip_act_lower_y);
    b.validate().unwrap();
    b.initialize(0.0).unwrap();
    b.calculate(0.0);
    println!(
        "t=0 F_req hip {:.6} knee {:.6} ankle {:.6}; len {:.6} {:.6} {:.6}",
        b.hip_tau / b.hip_act_arm,
        b.knee_tau / b.knee_act_arm,
        b.ankle_tau / b.ankle_act_arm,
        b.hip_act_length,
        b.knee_act_length,
        b.ankle_act_length
    );
    b.calculate(1.0);
    println!(
        "t=1 F_req hip {:.6} knee {:.6} ankle {:.6}; len {:.6} {:.6} {:.6}",
        b.hip_tau / b.hip_act_arm,
        b.knee_tau / b.knee_act_arm,
        b.ankle_tau / b.ankle_act_arm,
        b.hip_act_length,
        b.knee_act_length,
        b.ankle_act_length
    );
    println!("t | q a,k,h deg | tau a,k,h | len h,k,a mm | arm h,k,a mm | F_req h,k,a N | COM_x");
    for i in 0..=10 {
        let t = i as f64 * 0.1;
        b.calculate(t);
        let f = |tau: f64, arm: f64| {
            if arm.abs() > 1e-9 {
                tau / arm
            } else {
                f64::NAN
            }
        };
        println!("{t:.1} | {:.1} {:.1} {:.1} | {:.1} {:.1} {:.1} | {:.1} {:.1} {:.1} | {:.1} {:.1} {:.1} | {:.0} {:.0} {:.0} | {:.3}",
          b.ankle_q.to_degrees(), b.knee_q.to_degrees(), b.hip_q.to_degrees(), b.ankle_tau, b.knee_tau, b.hip_tau,
          b.hip_act_length*1e3, b.knee_act_length*1e3, b.ankle_act_length*1e3, b.hip_act_arm*1e3, b.knee_act_arm*1e3, b.ankle_act_arm*1e3,
          f(b.hip_tau, b.hip_act_arm), f(b.knee_tau, b.knee_act_arm), f(b.ankle_tau, b.ankle_act_arm), b.com_x);
    }
}
