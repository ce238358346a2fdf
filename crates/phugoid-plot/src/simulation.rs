//! The figure of a nonlinear 6-DOF run (notes ch. 3; `phugoid simulate --plot` and the Python
//! module's `Simulation._repr_svg_`): altitude h \[m\], the Earth-relative velocity
//! components V_N, V_E, V_D \[m/s\], the Euler angles ψ, θ, φ \[deg\] and the body rates p, q,
//! r \[deg/s\] against time t \[s\], in the panel layout of [`crate::response`] (two columns).
//!
//! It draws the SI channels of `phugoid::dynamics::output::history(.., Columns::Si)`; a
//! history without them (the NESC columns) has no panels and the figure refuses to draw.

use crate::response::{Panel, ResponseFigure};
use phugoid::history::TimeHistory;

/// The SI channels the figure shows: h (m), V_N, V_E, V_D (m/s), ψ, θ, φ (rad, drawn in deg)
/// and p, q, r (rad/s, drawn in deg/s).
pub const CHANNELS: [&str; 10] = [
    "altitude_m",
    "velocity_north_m_s",
    "velocity_east_m_s",
    "velocity_down_m_s",
    "roll_rad",
    "pitch_rad",
    "yaw_rad",
    "p_rad_s",
    "q_rad_s",
    "r_rad_s",
];

/// The panels of the [`CHANNELS`] that `history` has, in the history's channel order, angles
/// and rates in degrees, each y axis over the values' own range (absolute values: an
/// altitude of 2000 m ± 50 m fills its panel).
pub fn panels(history: &TimeHistory) -> Vec<Panel> {
    history
        .channels()
        .iter()
        .filter(|c| CHANNELS.contains(&c.name))
        .map(|c| Panel::new(c, true).absolute())
        .collect()
}

/// The figure of the run `history` (SI channels) under the title `title` (the scenario's name).
pub fn figure(title: impl Into<String>, history: &TimeHistory) -> ResponseFigure<'_> {
    ResponseFigure { title: title.into(), history, panels: panels(history) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use phugoid::history::Channel;

    /// A history with every shown channel and one that is not shown (the Mach number).
    fn history() -> TimeHistory {
        let time_s = vec![0.0, 1.0, 2.0];
        let mut columns: Vec<(Channel, Vec<f64>)> = CHANNELS
            .iter()
            .map(|&name| {
                let c = if name.ends_with("_rad") || name.ends_with("_rad_s") {
                    let unit = if name.ends_with("_s") { "rad/s" } else { "rad" };
                    Channel::angle(name, "x_deg", "x", unit, "an angle or rate")
                } else {
                    let unit = if name == "altitude_m" { "m" } else { "m/s" };
                    Channel::new(name, "x", unit, "a length or speed")
                };
                (c, vec![0.0, 1.0, 0.5])
            })
            .collect();
        columns.push((Channel::new("mach", "M", "-", "Mach number"), vec![0.1, 0.2, 0.3]));
        TimeHistory::from_columns(time_s, columns).expect("one value per time")
    }

    #[test]
    fn ten_panels_angles_and_rates_in_degrees() {
        let h = history();
        let f = figure("a run", &h);
        assert_eq!(f.panels.len(), CHANNELS.len());
        assert!(f.panels.iter().all(|p| p.channel != "mach"));
        for p in &f.panels {
            let angular = p.channel.ends_with("_rad") || p.channel.ends_with("_rad_s");
            assert_eq!(p.in_degrees, angular, "{}", p.channel);
        }
        let label = |name: &str| f.panels.iter().find(|p| p.channel == name).unwrap().label.clone();
        assert_eq!(label("altitude_m"), "x [m]");
        assert_eq!(label("velocity_down_m_s"), "x [m/s]");
        assert_eq!(label("pitch_rad"), "x [deg]");
        assert_eq!(label("q_rad_s"), "x [deg/s]");
        assert_eq!(f.grid(), (2, 5));
    }
}
