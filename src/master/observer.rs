//! Observers of a running simulation: CSV, plots, progress.
//!
//! The master calls [`Observer::start`] once with the names of the recorded variables,
//! [`Observer::record`] at every output time, and [`Observer::finish`] at the end. Provided here:
//! [`CsvWriter`] (fmpy / FMI cross-check CSV, written incrementally), [`Recorder`] (in memory,
//! for [`plot`] and tests) and [`Progress`] (a progress bar on stderr for long runs), plus the
//! run [`Summary`].

use std::fmt::{self, Write as _};
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Receives the values of the recorded variables at every output time.
pub trait Observer {
    /// Called once before the first [`record`](Observer::record), with the names of the
    /// recorded variables (without `time`).
    fn start(&mut self, names: &[String]) -> io::Result<()>;
    /// One output row: `time` in s and one value per name given to
    /// [`start`](Observer::start), in the same order.
    fn record(&mut self, time: f64, values: &[f64]) -> io::Result<()>;
    /// Called once after the last row (also after a failed run, when the master can).
    fn finish(&mut self) -> io::Result<()>;
}

impl<T: Observer + ?Sized> Observer for &mut T {
    fn start(&mut self, names: &[String]) -> io::Result<()> {
        (**self).start(names)
    }
    fn record(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        (**self).record(time, values)
    }
    fn finish(&mut self) -> io::Result<()> {
        (**self).finish()
    }
}

impl<T: Observer + ?Sized> Observer for Box<T> {
    fn start(&mut self, names: &[String]) -> io::Result<()> {
        (**self).start(names)
    }
    fn record(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        (**self).record(time, values)
    }
    fn finish(&mut self) -> io::Result<()> {
        (**self).finish()
    }
}

fn mismatch(expected: usize, got: usize) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidInput,
        format!("record: {got} values for {expected} recorded variables"),
    )
}

// ---------------------------------------------------------------------------------------------
// CSV

/// How often, at least, [`CsvWriter`] flushes its rows to the file (wall time).
pub const CSV_FLUSH_INTERVAL: Duration = Duration::from_millis(250);

/// CSV in the fmpy / FMI cross-check convention: first column `"time"`, header names
/// double-quoted, comma separated, values as shortest round-trip floats (`nan`, `inf`, `-inf`
/// for non-finite values; exponent form below 1e-5 and from 1e16 on in magnitude).
///
/// Written incrementally: each row goes to a buffer that is flushed to the file at least every
/// [`CSV_FLUSH_INTERVAL`] of wall time (checked at each row), at [`finish`](Observer::finish) and
/// on drop, so a run that fails keeps every row computed.
#[derive(Debug)]
pub struct CsvWriter {
    out: BufWriter<File>,
    path: PathBuf,
    columns: Option<usize>,
    last_flush: Instant,
    line: String,
}

impl CsvWriter {
    /// Creates (or truncates) the file at `path`.
    pub fn create(path: &Path) -> io::Result<Self> {
        let file = File::create(path).map_err(|e| with_path(path, e))?;
        Ok(Self {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            columns: None,
            last_flush: Instant::now(),
            line: String::new(),
        })
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn write_line(&mut self) -> io::Result<()> {
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| with_path(&self.path, e))?;
        if self.last_flush.elapsed() >= CSV_FLUSH_INTERVAL {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> io::Result<()> {
        self.last_flush = Instant::now();
        self.out.flush().map_err(|e| with_path(&self.path, e))
    }
}

/// Adds the file name to an I/O error's message.
fn with_path(path: &Path, e: io::Error) -> io::Error {
    io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// Appends `value` as the CSV writes it: shortest round-trip decimal, exponent form for very
/// small or large magnitudes, `nan` / `inf` / `-inf`.
fn push_value(line: &mut String, value: f64) {
    // Writing to a String cannot fail.
    let _ = if value.is_nan() {
        line.write_str("nan")
    } else if value.is_infinite() {
        line.write_str(if value > 0.0 { "inf" } else { "-inf" })
    } else if value == 0.0 || (1e-5..1e16).contains(&value.abs()) {
        write!(line, "{value}")
    } else {
        write!(line, "{value:e}")
    };
}

impl Observer for CsvWriter {
    fn start(&mut self, names: &[String]) -> io::Result<()> {
        if self.columns.is_some() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("{}: start called twice", self.path.display()),
            ));
        }
        self.line.clear();
        self.line.push_str("\"time\"");
        for name in names {
            self.line.push_str(",\"");
            self.line.push_str(&name.replace('"', "\"\""));
            self.line.push('"');
        }
        self.line.push('\n');
        self.columns = Some(names.len());
        self.write_line()
    }

    fn record(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        let expected = self.columns.ok_or_else(|| {
            io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("{}: record called before start", self.path.display()),
            )
        })?;
        if values.len() != expected {
            return Err(with_path(&self.path, mismatch(expected, values.len())));
        }
        self.line.clear();
        push_value(&mut self.line, time);
        for &v in values {
            self.line.push(',');
            push_value(&mut self.line, v);
        }
        self.line.push('\n');
        self.write_line()
    }

    fn finish(&mut self) -> io::Result<()> {
        self.flush()
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        let _ = self.out.flush();
    }
}

// ---------------------------------------------------------------------------------------------
// In memory

/// Keeps everything in memory (for plots and tests).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recorder {
    /// Names of the recorded variables (without `time`).
    pub names: Vec<String>,
    /// Output times, in s.
    pub time: Vec<f64>,
    /// One row per output time, one value per name.
    pub rows: Vec<Vec<f64>>,
}

impl Recorder {
    /// The values of variable `name` over time; `time` gives the output times unless a variable
    /// has that name. `None` if there is no such variable.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        match self.names.iter().position(|n| n == name) {
            Some(i) => Some(self.rows.iter().map(|row| row[i]).collect()),
            None if name == "time" => Some(self.time.clone()),
            None => None,
        }
    }
}

impl Observer for Recorder {
    fn start(&mut self, names: &[String]) -> io::Result<()> {
        self.names = names.to_vec();
        self.time.clear();
        self.rows.clear();
        Ok(())
    }

    fn record(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        if values.len() != self.names.len() {
            return Err(mismatch(self.names.len(), values.len()));
        }
        self.time.push(time);
        self.rows.push(values.to_vec());
        Ok(())
    }

    fn finish(&mut self) -> io::Result<()> {
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Progress

/// Wall time after which [`Progress`] shows its bar.
pub const PROGRESS_DELAY: Duration = Duration::from_secs(1);

/// Progress bar on stderr (indicatif), shown only once the run has lasted longer than
/// [`PROGRESS_DELAY`] of wall time, and only when stderr is a terminal. Cleared by
/// [`finish`](Progress::finish) or on drop. As an [`Observer`] it follows the recorded times.
#[derive(Debug)]
pub struct Progress {
    start: f64,
    stop: f64,
    began: Instant,
    bar: Option<ProgressBar>,
}

/// Resolution of the bar: positions per run.
const PROGRESS_STEPS: u64 = 1000;

impl Progress {
    /// A progress tracker for a run from `start` to `stop` (simulated time, in s). The wall clock
    /// starts now.
    pub fn new(start: f64, stop: f64) -> Self {
        Self {
            start,
            stop,
            began: Instant::now(),
            bar: None,
        }
    }

    /// Reports that the simulation has reached time `t` (s).
    pub fn set_time(&mut self, t: f64) {
        if self.bar.is_none() {
            if self.began.elapsed() < PROGRESS_DELAY {
                return;
            }
            let bar = ProgressBar::with_draw_target(
                Some(PROGRESS_STEPS),
                ProgressDrawTarget::stderr_with_hz(10),
            );
            if let Ok(style) = ProgressStyle::with_template(
                "[{elapsed_precise}] {wide_bar} {percent:>3}% {msg} (eta {eta})",
            ) {
                bar.set_style(style);
            }
            bar.reset_elapsed();
            self.bar = Some(bar);
        }
        if let Some(bar) = &self.bar {
            bar.set_position(self.position(t));
            bar.set_message(format!("t = {t:.6} s of {} s", self.stop));
        }
    }

    /// Bar position of time `t`: 0 at `start`, [`PROGRESS_STEPS`] at `stop`.
    fn position(&self, t: f64) -> u64 {
        let span = self.stop - self.start;
        let fraction = if span > 0.0 && t.is_finite() {
            ((t - self.start) / span).clamp(0.0, 1.0)
        } else {
            1.0
        };
        // In 0..=PROGRESS_STEPS by the clamp.
        (fraction * PROGRESS_STEPS as f64).round() as u64
    }

    /// Whether the bar has been created (the run has lasted longer than [`PROGRESS_DELAY`]).
    pub fn is_shown(&self) -> bool {
        self.bar.is_some()
    }

    /// Clears the bar from the terminal.
    pub fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

impl Observer for Progress {
    fn start(&mut self, _names: &[String]) -> io::Result<()> {
        Ok(())
    }
    fn record(&mut self, time: f64, _values: &[f64]) -> io::Result<()> {
        self.set_time(time);
        Ok(())
    }
    fn finish(&mut self) -> io::Result<()> {
        Progress::finish(self);
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Summary

/// Counts and timing of a finished run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Summary {
    /// Accepted communication steps.
    pub steps: u64,
    /// Rejected (rolled back and retried) communication steps.
    pub rejected_steps: u64,
    /// Fixed-point / Newton iterations over all steps.
    pub iterations: u64,
    /// Wall time of the run.
    pub wall_time: Duration,
    /// Simulated time span, in s.
    pub simulated_time: f64,
}

impl fmt::Display for Summary {
    /// E.g. `1000 steps, 3 rejected, 2500 iterations; 0.012 s wall for 1 s simulated: 83x faster
    /// than real time`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let wall = self.wall_time.as_secs_f64();
        write!(
            f,
            "{} steps, {} rejected, {} iterations; {wall:.3} s wall for {} s simulated",
            self.steps, self.rejected_steps, self.iterations, self.simulated_time
        )?;
        let sim = self.simulated_time;
        if !(sim.is_finite() && sim > 0.0) {
            return Ok(());
        }
        if wall <= 0.0 {
            return write!(f, ": faster than the clock can tell");
        }
        let ratio = |r: f64| {
            if r >= 10.0 {
                format!("{r:.0}")
            } else {
                format!("{r:.2}")
            }
        };
        if wall <= sim {
            write!(f, ": {}x faster than real time", ratio(sim / wall))
        } else {
            write!(f, ": {}x slower than real time", ratio(wall / sim))
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Plots

/// Registers the embedded DejaVu Sans as plotters' `sans-serif` (once per process), so text
/// renders without system fonts or fontconfig.
fn ensure_font() -> Result<(), String> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
                .map_err(|_| "cannot load the embedded DejaVu Sans font".to_string())
        })
        .clone()
}

/// The unit written at the end of a variable name as `[unit]` or `(unit)`, if any.
fn unit_of(name: &str) -> Option<&str> {
    let name = name.trim_end();
    let (open, close) = match name.chars().last()? {
        ']' => ('[', ']'),
        ')' => ('(', ')'),
        _ => return None,
    };
    let start = name.rfind(open)?;
    Some(name[start + 1..name.len() - close.len_utf8()].trim())
}

/// Compact tick labels: up to 4 significant digits, exponent form for very small/large values.
fn tick_label(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.2e}")
    } else {
        let decimals = (3 - a.log10().floor() as i32).clamp(0, 6) as usize;
        let s = format!("{v:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    }
}

/// `v`, or 0 when it is rounding noise next to an axis `span` (ticks computed as 0.1 * k).
fn snap(v: f64, span: f64) -> f64 {
    if v.abs() <= span.abs() * 1e-9 {
        0.0
    } else {
        v
    }
}

/// `(lo, hi)` of the finite values, widened when empty or flat so that the axis has a span.
fn finite_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        (-1.0, 1.0)
    } else if hi - lo <= f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        (lo - pad, hi + pad)
    } else {
        let pad = (hi - lo) * 0.05;
        (lo - pad, hi + pad)
    }
}

/// Runs of consecutive finite (time, value) points: a NaN or infinity breaks the line.
fn segments(time: &[f64], values: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for (&t, &v) in time.iter().zip(values) {
        if t.is_finite() && v.is_finite() {
            if let Some(last) = out.last_mut() {
                last.push((t, v));
            }
        } else if out.last().is_some_and(|s| !s.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

/// Pixel width of a plot.
const PLOT_WIDTH: u32 = 1000;
/// Pixel height of one panel.
const PANEL_HEIGHT: u32 = 300;

/// Plots recorded variables against time (s), PNG or SVG by the extension of `path`.
///
/// `names` are variables of `recorder` (all of them when empty). Up to three variables with the
/// same unit (written at the end of the name as `[unit]` or `(unit)`, or none) share one panel
/// with a legend; otherwise each variable gets its own panel, stacked over the common time axis.
/// The y axis is labelled with the variable name (so with its unit if the name gives one), the x
/// axis with `time [s]`. NaN and infinite values leave gaps. Text uses an embedded font, so no
/// system fonts are needed.
pub fn plot(recorder: &Recorder, names: &[String], path: &Path, title: &str) -> Result<(), String> {
    let names: Vec<String> = if names.is_empty() {
        recorder.names.clone()
    } else {
        names.to_vec()
    };
    let shared = names.len() <= 3 && names.iter().all(|n| unit_of(n) == unit_of(&names[0]));
    let panels: Vec<Vec<String>> = if shared {
        vec![names]
    } else {
        names.into_iter().map(|n| vec![n]).collect()
    };
    plot_panels(recorder, &panels, path, title)
}

/// Plots recorded variables in the given panels (one inner list per panel, drawn with a legend
/// when it holds more than one variable), stacked over the common time axis; otherwise as
/// [`plot`].
pub fn plot_panels(
    recorder: &Recorder,
    panels: &[Vec<String>],
    path: &Path,
    title: &str,
) -> Result<(), String> {
    let names: Vec<String> = panels.iter().flatten().cloned().collect();
    if names.is_empty() {
        return Err(format!("plot {}: no variables to plot", path.display()));
    }
    let mut columns = Vec::with_capacity(names.len());
    for name in &names {
        let column = recorder.column(name).ok_or_else(|| {
            format!(
                "plot {}: no recorded variable {name:?} (recorded: {})",
                path.display(),
                recorder.names.join(", ")
            )
        })?;
        columns.push(column);
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut next = 0;
    for panel in panels.iter().filter(|p| !p.is_empty()) {
        groups.push((next..next + panel.len()).collect());
        next += panel.len();
    }
    ensure_font()?;
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let height = 60 + PANEL_HEIGHT * groups.len() as u32;
    let size = (PLOT_WIDTH, height);
    let data = PlotData {
        time: &recorder.time,
        names: &names,
        columns: &columns,
        groups: &groups,
        title,
    };
    let context = |e: String| format!("plot {}: {e}", path.display());
    match extension.as_deref() {
        Some("png") => {
            draw(BitMapBackend::new(path, size).into_drawing_area(), &data).map_err(context)
        }
        Some("svg") => {
            draw(SVGBackend::new(path, size).into_drawing_area(), &data).map_err(context)
        }
        _ => Err(format!(
            "plot {}: unknown image format: use a .png or .svg file name",
            path.display()
        )),
    }
}

struct PlotData<'a> {
    time: &'a [f64],
    names: &'a [String],
    columns: &'a [Vec<f64>],
    groups: &'a [Vec<usize>],
    title: &'a str,
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, data: &PlotData) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let body = root
        .titled(data.title, ("sans-serif", 26).into_font())
        .map_err(err)?;
    let panels = body.split_evenly((data.groups.len(), 1));
    let (t0, t1) = finite_range(data.time.iter().copied());
    let (t0, t1) = match (data.time.first(), data.time.last()) {
        (Some(&a), Some(&b)) if a.is_finite() && b.is_finite() && b > a => (a, b),
        _ => (t0, t1),
    };
    for (panel, group) in panels.iter().zip(data.groups) {
        let (y0, y1) = finite_range(group.iter().flat_map(|&i| data.columns[i].iter().copied()));
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t1, y0..y1)
            .map_err(err)?;
        let y_desc = if group.len() == 1 {
            data.names[group[0]].clone()
        } else {
            unit_of(&data.names[group[0]]).map_or_else(String::new, |u| format!("[{u}]"))
        };
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(y_desc)
            .x_label_formatter(&|v| tick_label(snap(*v, t1 - t0)))
            .y_label_formatter(&|v| tick_label(snap(*v, y1 - y0)))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(err)?;
        for (k, &i) in group.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            let style = color.stroke_width(2);
            let mut first = true;
            for segment in segments(data.time, &data.columns[i]) {
                let series = chart
                    .draw_series(LineSeries::new(segment, style))
                    .map_err(err)?;
                if first && group.len() > 1 {
                    series.label(data.names[i].as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
                }
                first = false;
            }
        }
        if group.len() > 1 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 15))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(err)?;
        }
    }
    root.present().map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fs;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn csv_follows_the_cross_check_convention() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        let mut csv = CsvWriter::create(&path).unwrap();
        csv.start(&names(&["body.x [m]", "say \"hi\""])).unwrap();
        let rows = [
            (0.0, [1.0, -0.0]),
            (0.1, [0.1 + 0.2, 1e-7]),
            (1e-3, [1.5e300, f64::NAN]),
            (2.0, [f64::INFINITY, f64::NEG_INFINITY]),
            (3.0, [123456789.125, f64::MIN_POSITIVE]),
        ];
        for (t, v) in rows {
            csv.record(t, &v).unwrap();
        }
        assert!(csv.record(4.0, &[1.0]).is_err());
        csv.finish().unwrap();
        let text = fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(r#""time","body.x [m]","say ""hi""""#));
        assert_eq!(lines.next(), Some("0,1,-0"));
        assert_eq!(lines.next(), Some("0.1,0.30000000000000004,1e-7"));
        assert_eq!(lines.next(), Some("0.001,1.5e300,nan"));
        assert_eq!(lines.next(), Some("2,inf,-inf"));
        // Every finite value reads back to the same bits.
        let last: Vec<f64> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        assert_eq!(last, [3.0, 123456789.125, f64::MIN_POSITIVE]);
        assert_eq!(lines.next(), None);
    }

    #[test]
    fn csv_keeps_rows_of_a_run_that_fails() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("partial.csv");
        let result = std::panic::catch_unwind(|| {
            let mut csv = CsvWriter::create(&path).unwrap();
            csv.start(&names(&["x"])).unwrap();
            for i in 0..3 {
                csv.record(f64::from(i), &[f64::from(i) * 2.0]).unwrap();
            }
            panic!("solver diverged");
        });
        assert!(result.is_err());
        let text = fs::read_to_string(&path).unwrap();
        assert_eq!(text, "\"time\",\"x\"\n0,0\n1,2\n2,4\n");

        // Rows reach the file while the writer is still open once the flush interval passed.
        let path = dir.path().join("live.csv");
        let mut csv = CsvWriter::create(&path).unwrap();
        csv.start(&names(&["x"])).unwrap();
        std::thread::sleep(CSV_FLUSH_INTERVAL + Duration::from_millis(20));
        csv.record(0.5, &[1.0]).unwrap();
        assert_eq!(
            fs::read_to_string(&path).unwrap(),
            "\"time\",\"x\"\n0.5,1\n"
        );
        assert!(CsvWriter::create(&dir.path().join("no/such/dir.csv"))
            .unwrap_err()
            .to_string()
            .contains("dir.csv"));
    }

    #[test]
    fn csv_refuses_rows_before_the_header() {
        let dir = tempfile::tempdir().unwrap();
        let mut csv = CsvWriter::create(&dir.path().join("x.csv")).unwrap();
        assert!(csv.record(0.0, &[]).is_err());
        csv.start(&[]).unwrap();
        assert!(csv.start(&[]).is_err());
        csv.record(0.0, &[]).unwrap();
    }

    #[test]
    fn recorder_keeps_columns() {
        let mut r = Recorder::default();
        r.start(&names(&["a", "b"])).unwrap();
        r.record(0.0, &[1.0, 2.0]).unwrap();
        r.record(0.5, &[3.0, 4.0]).unwrap();
        assert!(r.record(1.0, &[1.0]).is_err());
        r.finish().unwrap();
        assert_eq!(r.column("b"), Some(vec![2.0, 4.0]));
        assert_eq!(r.column("time"), Some(vec![0.0, 0.5]));
        assert_eq!(r.column("c"), None);
        let mut boxed: Box<dyn Observer> = Box::new(Recorder::default());
        boxed.start(&names(&["z"])).unwrap();
        boxed.record(0.0, &[1.0]).unwrap();
    }

    #[test]
    fn progress_stays_hidden_for_short_runs() {
        let mut p = Progress::new(0.0, 2.0);
        p.set_time(1.0);
        assert!(!p.is_shown());
        assert_eq!(p.position(0.5), 250);
        assert_eq!(p.position(-1.0), 0);
        assert_eq!(p.position(9.0), PROGRESS_STEPS);
        assert_eq!(Progress::new(1.0, 1.0).position(1.0), PROGRESS_STEPS);
        assert_eq!(p.position(f64::NAN), PROGRESS_STEPS);
        p.began -= PROGRESS_DELAY;
        p.record(1.5, &[]).unwrap();
        assert!(p.is_shown());
        Observer::finish(&mut p).unwrap();
        assert!(!p.is_shown());
    }

    #[test]
    fn summary_reports_the_real_time_factor() {
        let s = Summary {
            steps: 1000,
            rejected_steps: 3,
            iterations: 2500,
            wall_time: Duration::from_millis(12),
            simulated_time: 1.0,
        };
        assert_eq!(
            s.to_string(),
            "1000 steps, 3 rejected, 2500 iterations; 0.012 s wall for 1 s simulated: 83x faster than real time"
        );
        let slow = Summary {
            wall_time: Duration::from_secs(5),
            simulated_time: 2.0,
            ..s
        };
        assert!(
            slow.to_string().ends_with(": 2.50x slower than real time"),
            "{slow}"
        );
        let empty = Summary::default().to_string();
        assert_eq!(
            empty,
            "0 steps, 0 rejected, 0 iterations; 0.000 s wall for 0 s simulated"
        );
    }

    #[test]
    fn tick_labels_and_units() {
        assert_eq!(tick_label(0.0), "0");
        assert_eq!(tick_label(0.25), "0.25");
        assert_eq!(tick_label(1500.0), "1500");
        assert_eq!(tick_label(-2.5), "-2.5");
        assert_eq!(tick_label(snap(-2.22e-16, 2.0)), "0");
        assert_eq!(tick_label(snap(1e-6, 1e-5)), "1.00e-6");
        assert_eq!(tick_label(1e-6), "1.00e-6");
        assert_eq!(unit_of("body.x [m]"), Some("m"));
        assert_eq!(unit_of("p (bar)"), Some("bar"));
        assert_eq!(unit_of("force"), None);
        assert_eq!(
            segments(&[0.0, 1.0, 2.0, 3.0], &[1.0, f64::NAN, 2.0, 3.0]),
            vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]
        );
        assert_eq!(finite_range([2.0, 2.0].into_iter()), (1.8, 2.2));
        assert_eq!(finite_range(std::iter::empty()), (-1.0, 1.0));
    }

    fn sine_recorder() -> Recorder {
        let mut r = Recorder::default();
        r.start(&names(&["sine [m]", "cosine [m]", "speed [m/s]"]))
            .unwrap();
        for i in 0..=400 {
            let t = f64::from(i) * 0.025;
            let speed = if i == 200 { f64::NAN } else { 2.0 * t.cos() };
            r.record(t, &[t.sin(), t.cos(), speed]).unwrap();
        }
        r
    }

    #[test]
    fn plots_png_and_svg() {
        let dir = tempfile::tempdir().unwrap();
        let r = sine_recorder();
        let png = dir.path().join("sine.png");
        plot(
            &r,
            &names(&["sine [m]", "cosine [m]"]),
            &png,
            "Sine and cosine",
        )
        .unwrap();
        let bytes = fs::read(&png).unwrap();
        assert!(bytes.len() > 5_000, "PNG of {} bytes", bytes.len());
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&bytes[12..16], b"IHDR");
        let width = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
        let height = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        assert_eq!((width, height), (PLOT_WIDTH, 60 + PANEL_HEIGHT));

        let panels = dir.path().join("panels.PNG");
        plot(&r, &[], &panels, "All variables").unwrap();
        let bytes = fs::read(&panels).unwrap();
        let height = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        assert_eq!(height, 60 + 3 * PANEL_HEIGHT);

        let svg = dir.path().join("sine.svg");
        plot(&r, &names(&["sine [m]", "speed [m/s]"]), &svg, "Sine").unwrap();
        let text = fs::read_to_string(&svg).unwrap();
        assert!(text.len() > 5_000 && text.contains("<svg") && text.contains("</svg>"));
        assert!(text.contains("speed [m/s]") && text.contains("time [s]"));

        if let Ok(keep) = std::env::var("EXOSIM_KEEP_PLOT") {
            fs::copy(&png, format!("{keep}-shared.png")).unwrap();
            fs::copy(&panels, format!("{keep}-panels.png")).unwrap();
        }
    }

    #[test]
    fn plot_errors_name_the_problem() {
        let dir = tempfile::tempdir().unwrap();
        let r = sine_recorder();
        let err = plot(&r, &names(&["nope"]), &dir.path().join("a.png"), "t").unwrap_err();
        assert!(
            err.contains("\"nope\"") && err.contains("sine [m]"),
            "{err}"
        );
        let err = plot(&r, &[], &dir.path().join("a.jpg"), "t").unwrap_err();
        assert!(err.contains("a.jpg") && err.contains(".png"), "{err}");
        let err = plot(&Recorder::default(), &[], &dir.path().join("a.png"), "t").unwrap_err();
        assert!(err.contains("no variables"), "{err}");
        let err = plot(&r, &[], &dir.path().join("missing/a.png"), "t").unwrap_err();
        assert!(err.contains("a.png"), "{err}");
    }
}
