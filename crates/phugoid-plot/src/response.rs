//! Time-response figures in the layout of the notes' figs 10-4/10-5 and 11-2/11-3: one panel
//! per quantity, all on the same time axis t \[s\], each y axis labelled with its symbol and
//! unit, and a title naming the aircraft, the condition and the input.
//!
//! The format follows the file extension: `.svg` (text kept as text, family
//! [`crate::fonts::FAMILY`]) or `.png` (text rasterised with the bundled DejaVu Sans).
//! Panels fill a single column up to four quantities and two columns beyond, top to bottom.
//! Long histories are thinned for drawing to at most [`MAX_POINTS`] points per curve, keeping
//! each bucket's minimum and maximum so that peaks and edges survive.

pub use crate::error::PlotError;
use crate::error::backend_message;
use crate::fonts;
use phugoid::history::{Channel, TimeHistory};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor;
use std::path::Path;

/// Width of one panel column, px.
pub const COLUMN_WIDTH_PX: u32 = 640;
/// Height of one panel row, px.
pub const ROW_HEIGHT_PX: u32 = 210;
/// Height of the title band, px.
pub const TITLE_HEIGHT_PX: u32 = 56;
/// Most points drawn per curve.
pub const MAX_POINTS: usize = 4000;

/// One panel: a channel of the history, drawn in its SI unit or in degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The channel's name in the history, e.g. "alpha_rad".
    pub channel: &'static str,
    /// Axis label, e.g. "α \[deg\]".
    pub label: String,
    /// Draw the values converted from rad (rad/s) to deg (deg/s).
    pub in_degrees: bool,
    /// The y range includes zero: the values are changes from the steady condition (a
    /// response); `false` for absolute values (a 6-DOF run's altitude), whose range is the
    /// data's own.
    pub from_zero: bool,
}

impl Panel {
    /// A panel of `channel`; with `degrees`, quantities in rad or rad/s are shown in deg or
    /// deg/s (the unit a reader of the notes' figures expects), and a load factor in g is
    /// labelled "-" (a ratio).
    pub fn new(channel: &Channel, degrees: bool) -> Self {
        if degrees && channel.degrees.is_some() {
            let unit = channel.unit.replace("rad", "deg");
            Self {
                channel: channel.name,
                label: format!("{} [{unit}]", channel.symbol),
                in_degrees: true,
                from_zero: true,
            }
        } else {
            let unit = if channel.unit == "g" { "-" } else { channel.unit };
            Self {
                channel: channel.name,
                label: format!("{} [{unit}]", channel.symbol),
                in_degrees: false,
                from_zero: true,
            }
        }
    }

    /// The same panel for absolute values: the y range is the data's, zero not forced in.
    pub fn absolute(self) -> Self {
        Self { from_zero: false, ..self }
    }
}

/// A panel's values as drawn, read from the history's store (degrees computed on the fly).
#[derive(Clone, Copy)]
struct Values<'a> {
    si: &'a [f64],
    in_degrees: bool,
}

impl Values<'_> {
    fn at(&self, k: usize) -> f64 {
        let v = self.si[k];
        if self.in_degrees { v.to_degrees() } else { v }
    }

    fn iter(&self) -> impl Iterator<Item = f64> + Clone + '_ {
        (0..self.si.len()).map(|k| self.at(k))
    }
}

/// A response figure: a title, the history it draws (time axis and channels) and the panels.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseFigure<'a> {
    /// Title, e.g. "Cessna Ce500 Citation I — cruise — δe step 0.005 rad".
    pub title: String,
    /// The history: its time t \[s\] is the horizontal axis.
    pub history: &'a TimeHistory,
    /// The panels, in reading order.
    pub panels: Vec<Panel>,
}

impl ResponseFigure<'_> {
    /// (columns, rows) of the panel grid.
    pub fn grid(&self) -> (usize, usize) {
        let n = self.panels.len().max(1);
        let columns = if n > 4 { 2 } else { 1 };
        (columns, n.div_ceil(columns))
    }

    /// The image size (width, height), px (SVG user units).
    pub fn size_px(&self) -> (u32, u32) {
        let (columns, rows) = self.grid();
        (COLUMN_WIDTH_PX * columns as u32, TITLE_HEIGHT_PX + ROW_HEIGHT_PX * rows as u32)
    }

    /// Draw to `path`, SVG or PNG by its extension.
    pub fn draw(&self, path: &Path) -> Result<(), PlotError> {
        let values = self.values()?;
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        fonts::register();
        let size = self.size_px();
        let fail = |message: String| PlotError::Draw { path: path.to_path_buf(), message };
        if matches!(ext.as_deref(), Some("svg" | "png")) {
            // The backends report an unwritable path only as a nested Debug dump
            // ("Drawing backend error: ImageError(IoError(Os { … }))"): try the file first.
            std::fs::File::create(path).map_err(|e| fail(e.to_string()))?;
        }
        match ext.as_deref() {
            Some("svg") => {
                let root = SVGBackend::new(path, size).into_drawing_area();
                self.render(&root, &values).map_err(|e| fail(backend_message(&e)))?;
                root.present().map_err(|e| fail(backend_message(&e)))
            }
            Some("png") => {
                let root = BitMapBackend::new(path, size).into_drawing_area();
                self.render(&root, &values).map_err(|e| fail(backend_message(&e)))?;
                root.present().map_err(|e| fail(backend_message(&e)))
            }
            _ => Err(PlotError::UnknownFormat { path: path.to_path_buf() }),
        }
    }

    /// The values of each panel, or why the figure cannot be drawn.
    fn values(&self) -> Result<Vec<Values<'_>>, PlotError> {
        let bad = |reason: String| Err(PlotError::BadData { reason });
        let time = self.history.time_s();
        if time.len() < 2 {
            return bad(format!("need at least 2 time samples, got {}", time.len()));
        }
        if self.panels.is_empty() {
            return bad("no panels".into());
        }
        let mut out = Vec::with_capacity(self.panels.len());
        for p in &self.panels {
            let Some(si) = self.history.get(p.channel) else {
                return bad(format!(
                    "panel '{}': the history has no channel '{}'",
                    p.label, p.channel
                ));
            };
            let values = Values { si, in_degrees: p.in_degrees };
            if let Some(v) = values.iter().find(|v| !v.is_finite()) {
                return bad(format!("panel '{}' has a non-finite value {v}", p.label));
            }
            out.push(values);
        }
        if let Some(t) = time.iter().find(|t| !t.is_finite()) {
            return bad(format!("time has a non-finite value {t}"));
        }
        Ok(out)
    }

    fn render<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        values: &[Values<'_>],
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let (width, _) = root.dim_in_pixel();
        let (title_area, body) = root.split_vertically(TITLE_HEIGHT_PX);
        let title_style = TextStyle::from((fonts::FAMILY, 22).into_font())
            .pos(text_anchor::Pos::new(text_anchor::HPos::Center, text_anchor::VPos::Center));
        title_area.draw(&Text::new(
            self.title.clone(),
            ((width / 2) as i32, (TITLE_HEIGHT_PX / 2) as i32),
            title_style,
        ))?;

        let (columns, rows) = self.grid();
        let cells = body.split_evenly((rows, columns));
        let time = self.history.time_s();
        let t0 = time[0];
        let t1 = *time.last().unwrap_or(&t0);
        let line = RGBColor(0, 70, 160);
        for (i, (panel, values)) in self.panels.iter().zip(values).enumerate() {
            // Fill the first column top to bottom, then the second.
            let (row, col) = (i % rows, i / rows);
            let area = &cells[row * columns + col];
            let (lo, hi) = padded_range(values.iter(), panel.from_zero);
            let mut chart = ChartBuilder::on(area)
                .margin_top(6)
                .margin_bottom(4)
                .margin_left(8)
                .margin_right(26)
                .x_label_area_size(40)
                .y_label_area_size(82)
                .build_cartesian_2d(t0..t1, lo..hi)?;
            let decimals = tick_decimals(hi - lo);
            let t_decimals = tick_decimals(t1 - t0);
            let y_format = |v: &f64| format!("{v:.decimals$}");
            let t_format = |t: &f64| format!("{t:.t_decimals$}");
            let mut mesh = chart.configure_mesh();
            mesh.y_desc(panel.label.as_str())
                .y_label_formatter(&y_format)
                .x_label_formatter(&t_format)
                .x_labels(8)
                .y_labels(5)
                .label_style((fonts::FAMILY, 14))
                .axis_desc_style((fonts::FAMILY, 16))
                .bold_line_style(RGBColor(220, 220, 220))
                .light_line_style(TRANSPARENT);
            // The shared time axis is named once, under the bottom panel of each column.
            let bottom = row == rows - 1 || i == self.panels.len() - 1;
            if bottom {
                mesh.x_desc("t [s]");
            }
            mesh.draw()?;
            if lo < 0.0 && hi > 0.0 {
                chart.draw_series(LineSeries::new(
                    [(t0, 0.0), (t1, 0.0)],
                    RGBColor(120, 120, 120).stroke_width(1),
                ))?;
            }
            chart.draw_series(LineSeries::new(
                thin(time, |k| values.at(k), MAX_POINTS),
                line.stroke_width(2),
            ))?;
        }
        Ok(())
    }
}

/// A history reduced, block by block as it is computed, to what a figure can show: at most
/// [`MAX_POINTS`] samples. A history that fits is kept whole; a longer one is cut into
/// [`MAX_POINTS`]/2 equal runs of samples, and each run keeps, for every channel, its minimum
/// and its maximum (in the order they occur), at the run's first and last time: peaks survive,
/// unlike with every n-th sample, and memory does not grow with the samples.
#[derive(Debug, Clone)]
pub struct PeakDecimation {
    channels: Vec<Channel>,
    samples: usize,
    runs: usize,
    /// Samples seen so far.
    seen: usize,
    time: Vec<f64>,
    values: Vec<Vec<f64>>,
    /// The run being collected: first and last time, and per channel (min, its sample, max,
    /// its sample).
    run: Option<Run>,
}

#[derive(Debug, Clone)]
struct Run {
    index: usize,
    first_s: f64,
    last_s: f64,
    extremes: Vec<(f64, usize, f64, usize)>,
}

impl PeakDecimation {
    /// For a history of `channels` with `samples` samples in all.
    pub fn new(channels: &[Channel], samples: usize) -> Self {
        let runs = if samples <= MAX_POINTS { samples } else { MAX_POINTS / 2 };
        Self {
            channels: channels.to_vec(),
            samples,
            runs,
            seen: 0,
            time: Vec::with_capacity(MAX_POINTS),
            values: vec![Vec::with_capacity(MAX_POINTS); channels.len()],
            run: None,
        }
    }

    /// Take in the next block of samples (the same channels, in time order).
    pub fn push(&mut self, block: &TimeHistory) {
        let columns: Vec<&[f64]> = block.columns().map(|c| c.values).collect();
        for (k, t) in block.time_s().iter().enumerate() {
            let global = self.seen + k;
            if self.samples <= MAX_POINTS {
                self.time.push(*t);
                for (out, c) in self.values.iter_mut().zip(&columns) {
                    out.push(c[k]);
                }
                continue;
            }
            let index = global * self.runs / self.samples;
            if self.run.as_ref().is_some_and(|r| r.index != index) {
                self.flush();
            }
            let run = self.run.get_or_insert_with(|| Run {
                index,
                first_s: *t,
                last_s: *t,
                extremes: columns.iter().map(|c| (c[k], global, c[k], global)).collect(),
            });
            run.last_s = *t;
            for (e, c) in run.extremes.iter_mut().zip(&columns) {
                let v = c[k];
                if v < e.0 {
                    (e.0, e.1) = (v, global);
                }
                if v > e.2 {
                    (e.2, e.3) = (v, global);
                }
            }
        }
        self.seen += block.samples();
    }

    fn flush(&mut self) {
        let Some(run) = self.run.take() else { return };
        self.time.extend([run.first_s, run.last_s]);
        for (out, (min, at_min, max, at_max)) in self.values.iter_mut().zip(run.extremes) {
            out.extend(if at_min <= at_max { [min, max] } else { [max, min] });
        }
    }

    /// The reduced history.
    pub fn finish(mut self) -> TimeHistory {
        self.flush();
        let columns = self.channels.into_iter().zip(self.values).collect();
        TimeHistory::from_columns(self.time, columns).expect("one value per time in every column")
    }
}

/// The y range of a panel with 8 % headroom, zero included when `from_zero` (a change from
/// the steady condition); a constant series gets the band ±10 % of its value (±1 at zero).
fn padded_range(values: impl Iterator<Item = f64> + Clone, from_zero: bool) -> (f64, f64) {
    let start = |x: f64| if from_zero { x } else { f64::NAN };
    let first = values.clone().find(|x| x.is_finite()).unwrap_or(0.0);
    let lo = values.clone().fold(start(0.0), f64::min).min(first);
    let hi = values.fold(start(0.0), f64::max).max(first);
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let pad = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - pad, hi + pad);
    }
    (lo - 0.08 * span, hi + 0.08 * span)
}

/// Decimals for tick labels over a range: about two significant digits of the range.
fn tick_decimals(range: f64) -> usize {
    (1 - range.log10().floor() as i32).clamp(0, 8) as usize
}

/// At most about `max_points` points of (t\[k\], v(k)): per bucket of samples, its minimum and
/// maximum in time order, plus the first and last sample.
fn thin(t: &[f64], v: impl Fn(usize) -> f64, max_points: usize) -> Vec<(f64, f64)> {
    if t.len() <= max_points {
        return t.iter().enumerate().map(|(k, t)| (*t, v(k))).collect();
    }
    let bucket = (2 * t.len()).div_ceil(max_points);
    let mut out = Vec::with_capacity(max_points + 2);
    out.push((t[0], v(0)));
    let mut start = 1;
    while start < t.len() - 1 {
        let end = (start + bucket).min(t.len() - 1);
        let (mut imin, mut imax) = (start, start);
        for i in start..end {
            if v(i) < v(imin) {
                imin = i;
            }
            if v(i) > v(imax) {
                imax = i;
            }
        }
        let (a, b) = if imin <= imax { (imin, imax) } else { (imax, imin) };
        out.push((t[a], v(a)));
        if b != a {
            out.push((t[b], v(b)));
        }
        start = end;
    }
    let last = t.len() - 1;
    out.push((t[last], v(last)));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A response panel's range reaches zero; an absolute one's is the data's, 8 % headroom of
    /// the span either way (2000 to 2050 m: 1996 to 2054 m, not −164 to 2214 m).
    #[test]
    fn absolute_panels_span_their_data_and_response_panels_reach_zero() {
        let h = [2000.0, 2050.0, 2025.0];
        let (lo, hi) = padded_range(h.iter().copied(), false);
        assert!((lo - 1996.0).abs() < 1e-9 && (hi - 2054.0).abs() < 1e-9, "{lo} {hi}");
        let (lo, hi) = padded_range(h.iter().copied(), true);
        assert!((lo + 164.0).abs() < 1e-9 && (hi - 2214.0).abs() < 1e-9, "{lo} {hi}");
        assert_eq!(padded_range([3.0, 3.0].into_iter(), false), (2.7, 3.3));
        assert_eq!(padded_range([0.0].into_iter(), true), (-1.0, 1.0));
    }

    const NAMES: [&str; 8] =
        ["x0_rad", "x1_rad", "x2_rad", "x3_rad", "x4_rad", "x5_rad", "x6_rad", "x7_rad"];
    const SYMBOLS: [&str; 8] = ["x0", "x1", "x2", "x3", "x4", "x5", "x6", "x7"];

    /// `channels` sine channels (x_i = sin((i + 1) t), rad) over 0-20 s at 0.01 s.
    fn history(channels: usize) -> TimeHistory {
        let time_s: Vec<f64> = (0..=2000).map(|k| k as f64 * 0.01).collect();
        let columns = (0..channels)
            .map(|i| {
                let channel = Channel::new(NAMES[i], SYMBOLS[i], "rad", "a test signal");
                (channel, time_s.iter().map(|t| (t * (i + 1) as f64).sin()).collect())
            })
            .collect();
        TimeHistory::from_columns(time_s, columns).unwrap()
    }

    /// Every channel of `history` as a panel in its SI unit.
    fn figure(history: &TimeHistory) -> ResponseFigure<'_> {
        ResponseFigure {
            title: "Test aircraft — cruise — δe step 0.005 rad".into(),
            history,
            panels: history.channels().iter().map(|c| Panel::new(c, false)).collect(),
        }
    }

    fn temp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("phugoid-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    /// The SVG parses as XML and carries the title and every axis label as text.
    /// A long history keeps at most MAX_POINTS samples, and every channel's extremes.
    #[test]
    fn decimation_keeps_the_peaks() {
        let n = 1_000_003;
        let time: Vec<f64> = (0..n).map(|k| k as f64 * 1e-3).collect();
        let spike: Vec<f64> = (0..n)
            .map(|k| {
                if k == 777_777 {
                    5.0
                } else if k == 3 {
                    -2.0
                } else {
                    0.0
                }
            })
            .collect();
        let h = TimeHistory::from_columns(
            time,
            vec![(Channel::new("alpha_rad", "α", "rad", "a spike"), spike)],
        )
        .unwrap();
        let mut d = PeakDecimation::new(h.channels(), n);
        d.push(&h);
        let small = d.finish();
        assert!(small.samples() <= MAX_POINTS);
        let v = &small["alpha_rad"];
        assert_eq!(v.iter().copied().fold(f64::MIN, f64::max), 5.0);
        assert_eq!(v.iter().copied().fold(f64::MAX, f64::min), -2.0);
        assert_eq!(small.time_s().first(), Some(&0.0));
        assert_eq!(small.time_s().last(), Some(&((n - 1) as f64 * 1e-3)));
    }

    #[test]
    fn svg_is_well_formed_with_title_and_labels() {
        let h = history(8);
        let fig = figure(&h);
        let path = temp("response.svg");
        fig.draw(&path).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("the SVG is well-formed XML");
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .collect();
        let want = [fig.title.as_str(), "t [s]", "x0 [rad]", "x7 [rad]"];
        for w in want {
            assert!(texts.iter().any(|t| t == w), "want a <text> '{w}', got {texts:?}");
        }
        let root = doc.root_element();
        let (w, h) = fig.size_px();
        assert_eq!(root.attribute("width"), Some(w.to_string().as_str()));
        assert_eq!(root.attribute("height"), Some(h.to_string().as_str()));
    }

    /// The PNG decodes and has the size of the panel grid: 2 columns × 4 rows for 8 panels.
    #[test]
    fn png_has_grid_dimensions() {
        let h = history(8);
        let fig = figure(&h);
        let path = temp("response.png");
        fig.draw(&path).unwrap();
        let img = image::open(&path).expect("the PNG decodes");
        let want = (2 * COLUMN_WIDTH_PX, TITLE_HEIGHT_PX + 4 * ROW_HEIGHT_PX);
        assert_eq!((img.width(), img.height()), want, "PNG size: want {want:?} px");
        // Something other than the white background was drawn.
        let rgb = img.to_rgb8();
        let dark = rgb.pixels().filter(|p| p.0.iter().all(|&c| c < 100)).count();
        assert!(dark > 1000, "only {dark} dark pixels: the text and curves did not render");
    }

    /// A panel in degrees is labelled in deg and draws 180/π times the stored radians.
    #[test]
    fn degree_panels_convert_while_drawing() {
        let alpha = Channel::angle("alpha_rad", "alpha_deg", "α", "rad", "angle of attack");
        let h = TimeHistory::from_columns(vec![0.0, 1.0], vec![(alpha, vec![0.0, 1.0])]).unwrap();
        let fig = ResponseFigure {
            title: "t".into(),
            history: &h,
            panels: vec![Panel::new(&alpha, true)],
        };
        assert_eq!(fig.panels[0].label, "α [deg]");
        let values = fig.values().unwrap();
        assert_eq!(values[0].at(1), 180.0 / std::f64::consts::PI);
    }

    #[test]
    fn rejects_unknown_extension_and_bad_data() {
        let h = history(2);
        let fig = figure(&h);
        assert!(matches!(fig.draw(Path::new("x.jpg")), Err(PlotError::UnknownFormat { .. })));
        let mut missing = figure(&h);
        missing.panels[1].channel = "nope_rad";
        assert!(matches!(missing.draw(&temp("bad.svg")), Err(PlotError::BadData { .. })));
        let mut with_nan = history(1);
        with_nan.columns_mut().1[0][3] = f64::NAN;
        assert!(matches!(figure(&with_nan).draw(&temp("nan.svg")), Err(PlotError::BadData { .. })));
    }

    /// The response figure and the root plot fail with the one `PlotError` of the crate, with
    /// the same variant and text for the same mistake.
    #[test]
    fn response_and_roots_share_one_error_type() {
        let h = history(2);
        let from_response: crate::PlotError = figure(&h).draw(Path::new("x.jpg")).unwrap_err();
        let from_roots: crate::PlotError = crate::roots::format_of(Path::new("x.jpg")).unwrap_err();
        let want = "plot file 'x.jpg' must end in .svg or .png";
        assert_eq!(from_response.to_string(), want);
        assert_eq!(from_roots.to_string(), want);
        assert!(matches!(from_roots, crate::PlotError::UnknownFormat { .. }));
    }

    /// Thinning keeps the extremes (a one-sample spike survives) and the end points.
    #[test]
    fn thinning_keeps_extremes() {
        let t: Vec<f64> = (0..100_001).map(f64::from).collect();
        let mut v = vec![0.0; t.len()];
        v[54_321] = 1.0;
        let p = thin(&t, |k| v[k], 1000);
        assert!(p.len() <= 1004, "{} points", p.len());
        assert!(p.contains(&(54_321.0, 1.0)));
        assert_eq!(p.first(), Some(&(0.0, 0.0)));
        assert_eq!(p.last(), Some(&(100_000.0, 0.0)));
    }
}
