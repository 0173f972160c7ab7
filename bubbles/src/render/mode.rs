//! The render modes: the report's figures 3–7.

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
}

impl RenderMode {
    /// All five, in figure order.
    pub const ALL: [RenderMode; 5] = [
        RenderMode::Radial,
        RenderMode::Noise,
        RenderMode::Cubemap,
        RenderMode::Final,
        RenderMode::Underwater,
    ];

    /// The name on the command line and in scene files.
    pub fn name(self) -> &'static str {
        match self {
            RenderMode::Radial => "radial",
            RenderMode::Noise => "noise",
            RenderMode::Cubemap => "cubemap",
            RenderMode::Final => "final",
            RenderMode::Underwater => "underwater",
        }
    }

    /// The report's figure number.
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
            RenderMode::Cubemap | RenderMode::Final | RenderMode::Underwater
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
                format!(
                    "unknown mode '{}' (expected radial, noise, cubemap, final or underwater)",
                    framework::input_file::excerpt(s)
                )
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_figures_are_3_to_7() {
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
