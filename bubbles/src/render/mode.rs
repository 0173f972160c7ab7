//! The render modes: the report's figures 3–7, and the physical soap film (figure 8).

use std::fmt;
use std::str::FromStr;

/// What the bubble shader shows. Its names (`name`, [`RenderMode::ALL`]) are the one
/// table: `FromStr` reads them for the command line, and scene files go through
/// `FromStr` too (`serde(try_from)`), so the two cannot disagree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, serde::Deserialize)]
#[serde(try_from = "String")]
pub enum RenderMode {
    /// Figure 3: only the radial colour component (the alpha's value in the gradient).
    Radial,
    /// Figure 4: only the noise colour component.
    Noise,
    /// Figure 5: only the dynamic cube map (opaque, mirror-like).
    Cubemap,
    /// Figure 6: all components blended with their weights.
    #[default]
    Final,
    /// Figure 7: the cube map with the varying alpha ("underwater bubbles").
    Underwater,
    /// Figure 8, not in the report: a free soap film as physics says — reflectance and
    /// tinted transmission from thickness and angle, a draining film (`shaders/bubbles/bubble.fs`).
    Physical,
}

impl RenderMode {
    /// All six, in figure order: the report's five, then physical.
    pub const ALL: [RenderMode; 6] = [
        RenderMode::Radial,
        RenderMode::Noise,
        RenderMode::Cubemap,
        RenderMode::Final,
        RenderMode::Underwater,
        RenderMode::Physical,
    ];

    /// The name on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            RenderMode::Radial => "radial",
            RenderMode::Noise => "noise",
            RenderMode::Cubemap => "cubemap",
            RenderMode::Final => "final",
            RenderMode::Underwater => "underwater",
            RenderMode::Physical => "physical",
        }
    }

    /// The figure number (3–7: the report's; 8: physical).
    pub fn figure(self) -> u32 {
        3 + self as u32
    }

    /// The value of the shader's `Mode` uniform.
    pub fn shader_value(self) -> i32 {
        self as i32
    }

    /// Whether the mode samples the bubbles' cube maps (if not, no capture is needed).
    pub fn samples_reflections(self) -> bool {
        matches!(
            self,
            RenderMode::Cubemap | RenderMode::Final | RenderMode::Underwater | RenderMode::Physical
        )
    }
}

impl fmt::Display for RenderMode {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl TryFrom<String> for RenderMode {
    type Error = String;
    fn try_from(s: String) -> Result<Self, String> {
        s.parse()
    }
}

impl FromStr for RenderMode {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        RenderMode::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = RenderMode::ALL.iter().map(|m| m.name()).collect();
                format!(
                    "unknown mode '{}' (expected {})",
                    framework::input_file::excerpt(s),
                    names.join(", ")
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_figures_are_3_to_8() {
        for (i, m) in RenderMode::ALL.into_iter().enumerate() {
            assert_eq!(m.name().parse::<RenderMode>().unwrap(), m);
            assert_eq!(m.figure(), 3 + i as u32);
        }
        assert!("glossy".parse::<RenderMode>().is_err());
        assert!(
            !RenderMode::Radial.samples_reflections() && !RenderMode::Noise.samples_reflections()
        );
    }
}
