//! Loading the bubble's resources: the gradient texture, the bubble program and its
//! pipelines.

use super::Sidedness;
use crate::physics::noise::NoiseVariant;
use crate::render::look::Look;
use crate::render::mode::RenderMode;
use crate::{physics::film_table, physics::gradient, physics::thin_film, Error};
use framework::render::{Blend, Cull};
use framework::{Pipeline, RenderState, ShaderProgram, SourceDir, Texture};
use std::path::Path;
use std::rc::Rc;

/// Loads the shipped gradient (embedded, or from the asset folder that replaces it).
pub fn load_shipped_gradient(gl: &framework::Gl) -> Result<Texture, Error> {
    const REL: &str = "thin_film_gradient.png";
    match crate::cli::assets::on_disk(REL) {
        Some(path) => load_gradient(gl, &path),
        None => {
            let path = crate::cli::assets::embedded_name(REL);
            let bytes = crate::cli::assets::GRADIENT_PNG.to_vec();
            let image = framework::image_io::decode_png(bytes, &path)?;
            checked_gradient(Texture::from_image(gl, &image, true)?, &path)
        }
    }
}

/// Loads the gradient PNG as an sRGB texture; a missing, corrupt or wrongly sized file is
/// an error naming it.
pub fn load_gradient(gl: &framework::Gl, path: &Path) -> Result<Texture, Error> {
    checked_gradient(Texture::from_png(gl, path, true)?, path)
}

fn checked_gradient(texture: Texture, path: &Path) -> Result<Texture, Error> {
    if (texture.width(), texture.height()) != (gradient::WIDTH, gradient::HEIGHT) {
        return Err(Error::Input(format!(
            "{}: the gradient must be {}x{} pixels, not {}x{} (make it with `bubbles gradient`)",
            path.display(),
            gradient::WIDTH,
            gradient::HEIGHT,
            texture.width(),
            texture.height()
        )));
    }
    Ok(texture)
}

fn bubble_defines(noise: NoiseVariant) -> String {
    format!(
        "#define SNOISE_VARIANT {}\n#define FILM_MAX_NM {:.1}\n#define FILM_TEXELS {:.1}\n\
         #define MAX_WOBBLE {:?}\n#define FILM_TABLE_W {:.1}\n#define FILM_TABLE_H {:.1}\n\
         #define MAX_GLINTS {}\n#define MAX_CORRECTED_LAMPS {}\n",
        noise.define(),
        gradient::MAX_THICKNESS_NM,
        gradient::WIDTH as f64,
        crate::render::bubble::MAX_WOBBLE,
        film_table::THICKNESS_TEXELS as f64,
        film_table::COS_TEXELS as f64,
        super::MAX_GLINTS,
        crate::reflections::settings::MAX_CORRECTED_LAMPS,
    )
}

/// The physical mode's reflectance table as an RGBA32F texture (linear filtering,
/// clamped), integrated on the CPU at start-up (`physics/film_table.rs`).
pub fn film_table_texture(gl: &framework::Gl) -> Result<Texture, Error> {
    let table = film_table::FilmTable::compute(&thin_film::FilmColour::new());
    let texels = table.rgba_f32();
    let bytes: Vec<u8> = texels.iter().flat_map(|v| v.to_ne_bytes()).collect();
    Ok(Texture::with_data(
        gl,
        film_table::THICKNESS_TEXELS,
        film_table::COS_TEXELS,
        framework::TextureFormat::Rgba32F,
        Some(&bytes),
    )?)
}

/// Loads the bubble program for a noise variant, with its look; `lamp_correction`: with
/// stale maps corrected for their lamps (`shaders/bubbles/common/lamp_correction.glsl`), compiled in
/// only then, since llvmpipe pays for a branch on a uniform even when none takes it.
pub fn load_bubble_program(
    gl: &framework::Gl,
    dir: &SourceDir,
    noise: NoiseVariant,
    look: &Look,
    lamp_correction: bool,
) -> Result<ShaderProgram, Error> {
    let mut defines = bubble_defines(noise);
    if lamp_correction {
        defines.push_str("#define LAMP_CORRECTION 1\n");
    }
    let program = ShaderProgram::load(gl, dir, "bubbles/bubble", &defines)?;
    look.apply(&program);
    // A draw is a shell unless it says it is a silhouette's polygon (`draw.rs`); the
    // value a program keeps from its last draw must not carry over to the next.
    program.set_uniform("Silhouette", 0);
    Ok(program)
}

/// What a bubble draw's program is specialised for: each choice a constant of its
/// GLSL (`shaders/bubbles/common/bubble_variant.glsl`), so that llvmpipe, which runs
/// both sides of a branch on a uniform, pays for no path the draw does not take.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BubbleVariant {
    /// The render mode.
    pub mode: RenderMode,
    /// The surface it draws.
    pub surface: DrawnSurface,
    /// Whether a map captured elsewhere is looked up through the parallax correction.
    pub parallax: bool,
    /// Whether the lamp correction is left out (a program that has it, drawing a
    /// bubble whose map no lamp changed since: `BubbleDraw::lamps`).
    pub lamps_unchanged: bool,
}

/// The surface a bubble draw shades.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawnSurface {
    /// The sphere mesh, wobbled in the vertex stage (the report's).
    Mesh,
    /// A shell around the true surface, which each pixel finds by a ray cast.
    Exact,
    /// A mesh wobbled once this frame by transform feedback (bubbles in cube faces).
    PreWobbledMesh,
}

impl BubbleVariant {
    /// The variant the main view of `scene` draws in `mode`.
    pub fn main_view(scene: &crate::cli::scene::Scene, mode: RenderMode) -> Self {
        BubbleVariant {
            mode,
            surface: if scene.reflections.exact_surface() {
                DrawnSurface::Exact
            } else {
                DrawnSurface::Mesh
            },
            parallax: scene.reflections.corrections.parallax && scene.courtyard,
            lamps_unchanged: false,
        }
    }

    /// The same, for a bubble whose map the lamps light as they are now.
    pub fn with_lamps_unchanged(self) -> Self {
        BubbleVariant {
            lamps_unchanged: true,
            ..self
        }
    }

    /// The same, drawing a bubble into a cube face as its mesh wobbled this frame.
    pub fn pre_wobbled(self) -> Self {
        BubbleVariant {
            surface: DrawnSurface::PreWobbledMesh,
            ..self
        }
    }

    /// The defines that make the bubble program this variant.
    fn defines(&self) -> String {
        let mut d = format!(
            "#define VARIANT_MODE {}\n#define VARIANT_EXACT_SURFACE {}\n#define VARIANT_PARALLAX {}\n\
             #define VARIANT_MODAL_SHAPE {}\n",
            self.mode.shader_value(),
            self.surface == DrawnSurface::Exact,
            self.parallax,
            self.mode == RenderMode::Physical
        );
        if self.surface == DrawnSurface::PreWobbledMesh {
            d.push_str("#define FACE_MESH 1\n");
        }
        if self.lamps_unchanged {
            d.push_str("#define VARIANT_LAMPS_UNCHANGED 1\n");
        }
        d
    }
}
/// Loads the program that wobbles a bubble's mesh once a frame by transform feedback
/// (`shaders/bubbles/bubble_wobble.vs`), with the bubble program's defines so that its noise
/// and clamp are the same.
pub fn load_wobble_program(
    gl: &framework::Gl,
    dir: &SourceDir,
    noise: NoiseVariant,
) -> Result<ShaderProgram, Error> {
    let varyings = ["WobbledVertex", "WobbledNormal"];
    Ok(ShaderProgram::load_feedback(
        gl,
        dir,
        "bubbles/bubble_wobble",
        &bubble_defines(noise),
        &varyings,
    )?)
}

/// The uniforms of a bubble node that the wobble reads, copied out of its own.
pub fn wobble_uniforms(node: &framework::resources::Uniforms) -> framework::resources::Uniforms {
    let mut u = framework::resources::Uniforms::new();
    for name in [
        "WobbleAmplitude",
        "WobbleFrequency",
        "WobblePhase",
        "NoiseOffset",
        "ModalShape",
        "ShapeModes",
    ] {
        if let Some(v) = node.get(name) {
            u.set(name, v.clone());
        }
    }
    u
}

/// The bubble program's ways of drawing, all translucent (depth test, no depth write):
/// both sides in one draw, the report's way, or back faces then front faces, the fix
/// of its far-side defect. Pipelines of one program, so no draw changes another's
/// state. The blending is the mode's: alpha for the report's modes, a per-channel
/// transmittance (dual-source) for the physical film.
pub struct BubblePipelines {
    /// The program they share: the bubble program specialised as `variant` (its uniform
    /// values are the bubble program's: the gradient, the look, the lamps).
    pub program: Rc<ShaderProgram>,
    /// What it is specialised for.
    pub variant: BubbleVariant,
    /// Culling off; then front faces culled (the far wall); then back faces culled (the
    /// near wall). In this order so each sidedness is one slice of it.
    pipelines: [Rc<Pipeline>; 3],
}

impl BubblePipelines {
    /// The three pipelines of `base` specialised as `variant`.
    pub fn new(base: &ShaderProgram, variant: BubbleVariant) -> Result<Self, Error> {
        let program = base.specialised(&variant.defines())?;
        let blend = Self::blend_for(variant.mode);
        let with = |cull, label| {
            let state = RenderState::translucent(cull).with_blend(blend);
            Pipeline::new(program.clone(), state, label)
        };
        Ok(BubblePipelines {
            pipelines: [
                with(Cull::None, ""),
                with(Cull::Front, "back faces"),
                with(Cull::Back, "front faces"),
            ],
            program,
            variant,
        })
    }

    /// How `mode` blends: alpha for the report's modes, a per-channel transmittance
    /// for the physical film.
    pub fn blend_for(mode: RenderMode) -> Blend {
        if mode == RenderMode::Physical {
            Blend::Transmit
        } else {
            Blend::Alpha
        }
    }

    /// The blending of these pipelines.
    pub fn blend(&self) -> Blend {
        self.pipelines[0].state().blend
    }

    /// Both sides in one draw: the pipeline bubble nodes carry for their pass.
    pub fn both_sides(&self) -> &Rc<Pipeline> {
        &self.pipelines[0]
    }

    /// With the lamp correction in `base` (`corrected`): the pipelines of `variant`
    /// without it.
    pub fn lamps_unchanged(
        base: &ShaderProgram,
        variant: BubbleVariant,
        corrected: bool,
    ) -> Result<Option<Self>, Error> {
        corrected
            .then(|| Self::new(base, variant.with_lamps_unchanged()))
            .transpose()
    }

    /// The one draw of a bubble drawn into a cube face as its wobbled mesh
    /// (`DrawnSurface::PreWobbledMesh`), which shades both walls where it draws the near
    /// one (`bubble.fs`, `far_wall`): its front faces; its back faces, each wall alone,
    /// when the face's eye is inside it (`eye_inside`) and it has no near wall.
    pub fn face_mesh_draw(&self, eye_inside: bool) -> &[Rc<Pipeline>] {
        match eye_inside {
            false => &self.pipelines[2..],
            true => &self.pipelines[1..2],
        }
    }

    /// The draws of one bubble, in order.
    pub fn draws(&self, sidedness: Sidedness) -> &[Rc<Pipeline>] {
        match sidedness {
            Sidedness::SinglePass => &self.pipelines[..1],
            Sidedness::TwoPass => &self.pipelines[1..],
        }
    }
}
