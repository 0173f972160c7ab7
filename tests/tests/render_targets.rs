//! Render targets on both backends: every format is complete and really stores what is
//! rendered; cube faces and layered cube maps attach; failures name the target.

use framework::render::ClearAction;
use framework::{
    Attachment, CubeFace, CubeMap, DepthAttachment, RenderTarget, RenderTargetDesc, Renderer,
    Texture, TextureFormat,
};
use glam::Vec4;
use integration_tests::{context, BACKENDS};
use std::rc::Rc;

#[test]
fn every_colour_format_is_complete_and_holds_a_cleared_value() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let mut r = Renderer::new(&ctx).unwrap();
        for format in TextureFormat::ALL.into_iter().filter(|f| !f.is_depth()) {
            let t = RenderTarget::with_textures(
                gl,
                &format!("{format:?}"),
                8,
                4,
                &[format],
                Some(TextureFormat::Depth24),
            )
            .unwrap_or_else(|e| panic!("{backend:?} {format:?}: {e}"));
            let value = Vec4::new(0.25, 0.5, 0.75, 1.0);
            r.begin_pass(&t, ClearAction::color_and_depth(value));
            r.end_pass();
            let px = t.read_rgba_f32(0).unwrap();
            // Channels the format lacks read back as 0 (G, B) or 1 (A).
            let channels = match format {
                TextureFormat::R32F => 1,
                TextureFormat::Rg16F => 2,
                TextureFormat::R11fG11fB10f => 3,
                _ => 4,
            };
            for c in 0..channels {
                // 8-bit formats quantise; sRGB stores encoded and reads back linear.
                assert!(
                    (px[c] - value[c]).abs() < 0.01,
                    "{backend:?} {format:?} channel {c}: {}",
                    px[c]
                );
            }
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn float_targets_keep_values_above_one() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut r = Renderer::new(&ctx).unwrap();
        let t = RenderTarget::with_textures(ctx.gl(), "hdr", 4, 4, &[TextureFormat::Rgba16F], None)
            .unwrap();
        r.begin_pass(&t, ClearAction::color(Vec4::new(12.5, 0.0, 1000.0, 1.0)));
        r.end_pass();
        let px = t.read_rgba_f32(0).unwrap();
        assert_eq!((px[0], px[2]), (12.5, 1000.0), "{backend:?}");
    }
}

#[test]
fn a_texture_written_again_holds_the_new_values_and_a_wrong_length_is_refused() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let t = Rc::new(Texture::empty(ctx.gl(), 3, 2, TextureFormat::Rgba32F).unwrap());
        let values: Vec<f32> = (0..3 * 2 * 4).map(|i| i as f32 * 0.5 - 3.0).collect();
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
        t.write(&bytes).unwrap();
        let target = RenderTarget::new(
            ctx.gl(),
            RenderTargetDesc {
                name: "written".into(),
                colors: vec![Attachment::Texture(t.clone())],
                depth: DepthAttachment::None,
            },
        )
        .unwrap();
        assert_eq!(target.read_rgba_f32(0).unwrap(), values, "{backend:?}");
        let e = t.write(&bytes[..bytes.len() - 4]).unwrap_err().to_string();
        assert!(
            e.contains("texture write") && e.contains("3x2"),
            "{backend:?}: {e}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn every_depth_format_is_complete_sampleable_and_shareable() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        for format in TextureFormat::ALL.into_iter().filter(|f| f.is_depth()) {
            let a =
                RenderTarget::with_textures(gl, "a", 16, 16, &[TextureFormat::Rgba8], Some(format))
                    .unwrap_or_else(|e| panic!("{backend:?} {format:?}: {e}"));
            let depth = a.depth().unwrap().clone();
            let colour = Rc::new(Texture::empty(gl, 16, 16, TextureFormat::Rgba16F).unwrap());
            let b = RenderTarget::new(
                gl,
                RenderTargetDesc {
                    name: "b".into(),
                    colors: vec![Attachment::Texture(colour)],
                    depth: DepthAttachment::Shared(depth),
                },
            )
            .unwrap();
            assert_eq!(
                a.depth_texture().unwrap().raw(),
                b.depth_texture().unwrap().raw()
            );
            let depth_only = RenderTarget::depth_only(gl, "depth only", 16, 16, format)
                .unwrap_or_else(|e| panic!("{backend:?} depth-only {format:?}: {e}"));
            assert_eq!(depth_only.width(), 16);
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn cube_faces_and_layered_cube_maps_attach() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let mut r = Renderer::new(&ctx).unwrap();
        for format in [
            TextureFormat::Rgba8,
            TextureFormat::Rgba16F,
            TextureFormat::R11fG11fB10f,
        ] {
            let cube = Rc::new(CubeMap::empty(gl, 8, format).unwrap());
            for (i, face) in CubeFace::ALL.into_iter().enumerate() {
                let t = RenderTarget::new(
                    gl,
                    RenderTargetDesc {
                        name: format!("face {}", face.label()),
                        colors: vec![Attachment::CubeFace(cube.clone(), face)],
                        depth: DepthAttachment::New(TextureFormat::Depth24),
                    },
                )
                .unwrap_or_else(|e| panic!("{backend:?} {format:?} {}: {e}", face.label()));
                let red = Vec4::new(i as f32 / 8.0, 0.0, 0.0, 1.0);
                r.begin_pass(&t, ClearAction::color_and_depth(red));
                r.end_pass();
            }
            // Each face kept its own value.
            for (i, face) in CubeFace::ALL.into_iter().enumerate() {
                let t = RenderTarget::new(
                    gl,
                    RenderTargetDesc {
                        name: "read".into(),
                        colors: vec![Attachment::CubeFace(cube.clone(), face)],
                        depth: DepthAttachment::None,
                    },
                )
                .unwrap();
                let px = t.read_rgba_f32(0).unwrap();
                assert!(
                    (px[0] - i as f32 / 8.0).abs() < 0.01,
                    "{backend:?} {format:?} face {i}: {}",
                    px[0]
                );
            }
            let depth_cube = Rc::new(CubeMap::empty(gl, 8, TextureFormat::Depth32F).unwrap());
            RenderTarget::new(
                gl,
                RenderTargetDesc {
                    name: "layered".into(),
                    colors: vec![Attachment::CubeLayered(cube.clone())],
                    depth: DepthAttachment::Shared(Attachment::CubeLayered(depth_cube)),
                },
            )
            .unwrap_or_else(|e| panic!("{backend:?} layered {format:?}: {e}"));
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn mismatched_or_empty_targets_are_errors_that_name_the_target() {
    let ctx = context(BACKENDS[0]);
    let gl = ctx.gl();
    let a = Rc::new(Texture::empty(gl, 8, 8, TextureFormat::Rgba8).unwrap());
    let b = Rc::new(Texture::empty(gl, 4, 4, TextureFormat::Rgba8).unwrap());
    let err = RenderTarget::new(
        gl,
        RenderTargetDesc {
            name: "lopsided".into(),
            colors: vec![Attachment::Texture(a.clone()), Attachment::Texture(b)],
            depth: DepthAttachment::None,
        },
    )
    .err()
    .unwrap()
    .to_string();
    assert!(err.contains("lopsided") && err.contains("differs"), "{err}");
    let err = RenderTarget::new(
        gl,
        RenderTargetDesc {
            name: "nothing".into(),
            colors: vec![],
            depth: DepthAttachment::None,
        },
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        err.contains("nothing") && err.contains("no attachments"),
        "{err}"
    );
    let err = RenderTarget::new(
        gl,
        RenderTargetDesc {
            name: "depth as colour".into(),
            colors: vec![Attachment::Texture(Rc::new(
                Texture::empty(gl, 8, 8, TextureFormat::Depth24).unwrap(),
            ))],
            depth: DepthAttachment::None,
        },
    )
    .err()
    .unwrap()
    .to_string();
    assert!(err.contains("depth as colour"), "{err}");
    assert!(Texture::empty(gl, 0, 8, TextureFormat::Rgba8).is_err());
}
