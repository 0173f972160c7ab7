//! `ShaderProgram::specialised`, on both backends: the same files with more defines,
//! which turn a uniform into a constant; built once per set of defines; the program's
//! uniform values shared with it; a layered variant cannot be specialised. And a
//! program's options (`#pragma option NAME`), which a draw's values make constants
//! (`ShaderProgram::variant_for`).

use framework::render::{ClearAction, Draw};
use framework::{
    Pipeline, RenderState, RenderTarget, Renderer, ShaderProgram, SourceDir, TextureFormat,
    Uniforms,
};
use glam::{Vec3, Vec4};
use integration_tests::{context, output_dir, BACKENDS};
use std::rc::Rc;

/// A full-screen triangle whose colour is `Tint × Gain`; with `FIXED_TINT`, `Tint` is
/// the constant red.
const FS: &str = "#ifdef FIXED_TINT
const vec3 Tint = vec3(1.0, 0.0, 0.0);
#else
uniform vec3 Tint;
#endif
uniform float Gain;
out vec4 Colour;
void main() { Colour = vec4(Tint * Gain, 1.0); }
";
const VS: &str = "void main()
{
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
";

/// The files of program `name` (the full-screen `VS` and `fs`) written into a folder of
/// their own under the tests' output.
fn program_files(folder: &str, name: &str, fs: &str) -> std::path::PathBuf {
    let dir = output_dir().join(folder);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(format!("{name}.vs")), VS).unwrap();
    std::fs::write(dir.join(format!("{name}.fs")), fs).unwrap();
    dir
}

/// On `ctx`: a renderer, a 4×4 target, and program `name` loaded from `dir`.
fn setup(
    ctx: &framework::HeadlessContext,
    dir: &std::path::Path,
    name: &str,
) -> (Renderer, RenderTarget, Rc<ShaderProgram>) {
    let gl = ctx.gl();
    let r = Renderer::new(ctx).unwrap();
    let target =
        RenderTarget::with_textures(gl, name, 4, 4, &[TextureFormat::Rgba16F], None).unwrap();
    let program = ShaderProgram::load(gl, &SourceDir::disk(dir), name, "").unwrap();
    (r, target, Rc::new(program))
}

/// The colour `program` draws over a 4×4 target.
fn drawn(r: &mut Renderer, target: &RenderTarget, program: &Rc<ShaderProgram>) -> Vec4 {
    let pipeline = Pipeline::new(program.clone(), RenderState::fullscreen(), "tint");
    r.begin_pass(target, ClearAction::color(Vec4::ZERO));
    r.apply_pipeline(&pipeline);
    r.draw(Draw::fullscreen()).unwrap();
    r.end_pass();
    let px = target.read_rgba_f32(0).unwrap();
    Vec4::new(px[0], px[1], px[2], px[3])
}

#[test]
fn a_specialised_program_fixes_its_constants_and_shares_the_rest() {
    let dir = program_files("specialised_programs", "tint", FS);
    for backend in BACKENDS {
        let ctx = context(backend);
        let (mut r, target, base) = setup(&ctx, &dir, "tint");
        base.set_uniform("Tint", Vec3::new(0.0, 0.0, 1.0));
        base.set_uniform("Gain", 0.5f32);
        let fixed = base.specialised("#define FIXED_TINT 1\n").unwrap();
        let again = base.specialised("#define FIXED_TINT 1\n").unwrap();
        assert!(
            Rc::ptr_eq(&fixed, &again),
            "{backend:?}: built once per defines"
        );
        assert!(base.has_uniform("Tint") && !fixed.has_uniform("Tint"));

        let (b, f) = (
            drawn(&mut r, &target, &base),
            drawn(&mut r, &target, &fixed),
        );
        println!("specialised {backend:?}: the program draws {b}, its variant {f}");
        assert_eq!(b, Vec4::new(0.0, 0.0, 0.5, 1.0), "{backend:?}: the uniform");
        assert_eq!(
            f,
            Vec4::new(0.5, 0.0, 0.0, 1.0),
            "{backend:?}: the constant"
        );
        // A value set on the program after the variant was made reaches the variant.
        base.set_uniform("Gain", 2.0f32);
        let f = drawn(&mut r, &target, &fixed);
        assert_eq!(
            f,
            Vec4::new(2.0, 0.0, 0.0, 1.0),
            "{backend:?}: shared values"
        );

        let layered = base.layered().unwrap();
        let refused = layered.specialised("#define FIXED_TINT 1\n");
        assert!(
            refused.is_err(),
            "{backend:?}: a layered variant is not specialised"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// `Tint` where `Mode` is 1, green otherwise; `Mode` an option.
const OPTION_FS: &str = "#pragma option Mode
#ifdef OPTION_Mode
const int Mode = OPTION_Mode;
#else
uniform int Mode;
#endif
uniform vec3 Tint;
out vec4 Colour;
void main() { Colour = vec4(Mode == 1 ? Tint : vec3(0.0, 1.0, 0.0), 1.0); }
";

#[test]
fn a_draw_is_shaded_by_the_variant_its_option_values_make() {
    let dir = program_files("program_options", "mode", OPTION_FS);
    for backend in BACKENDS {
        let ctx = context(backend);
        let (mut r, target, base) = setup(&ctx, &dir, "mode");
        base.set_uniform("Tint", Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(base.options(), ["Mode"], "{backend:?}");
        let mut one = Uniforms::new();
        one.set("Mode", 1);
        let mut frame = Uniforms::new();
        frame.set("Mode", 0);
        let variant = |values: &[&Uniforms]| base.variant_for(values).unwrap().unwrap();

        // The node's value, a constant of the variant, which the program's own
        // specialisation by that define is.
        let v1 = variant(&[&one]);
        let by_define = base.specialised("#define OPTION_Mode 1\n").unwrap();
        assert!(
            Rc::ptr_eq(&v1, &by_define),
            "{backend:?}: one variant per value"
        );
        assert!(base.has_uniform("Mode") && !v1.has_uniform("Mode"));
        assert_eq!(drawn(&mut r, &target, &v1), Vec4::new(0.0, 0.0, 1.0, 1.0));
        // The first of the values given wins; none given is GL's 0.
        let v0 = variant(&[&frame, &one]);
        assert!(Rc::ptr_eq(&v0, &variant(&[])), "{backend:?}: unset is 0");
        assert_eq!(drawn(&mut r, &target, &v0), Vec4::new(0.0, 1.0, 0.0, 1.0));
        // A value of another type leaves the option a uniform.
        let mut float = Uniforms::new();
        float.set("Mode", 1.0f32);
        assert!(variant(&[&float]).has_uniform("Mode"), "{backend:?}");
        // A variant is not specialised again.
        assert!(v1.variant_for(&[&one]).unwrap().is_none(), "{backend:?}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
