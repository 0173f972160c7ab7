//! Rebuilding the mip chain of some faces of a cube map (`CubeMap::generate_face_mipmaps`,
//! what a time-sliced capture calls) against `glGenerateMipmap` of the whole map, on both
//! backends: the rebuilt faces bit-identical at every level, the others left alone.

use framework::{CubeFace, CubeMap, Gl, TextureFormat};
use glow::HasContext;
use integration_tests::{context, BACKENDS};

/// A face's level 0: a pattern of `seed` with detail at every scale (so that every level
/// differs from its neighbours), RGBA f32.
fn pattern(size: u32, seed: u32) -> Vec<f32> {
    let mut v = Vec::with_capacity((size * size * 4) as usize);
    let mut state = seed.wrapping_mul(2_654_435_761).wrapping_add(12_345);
    for _ in 0..size * size * 4 {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        v.push((state % 4096) as f32 / 512.0);
    }
    v
}

fn upload(gl: &Gl, cube: &CubeMap, face: CubeFace, data: &[f32]) {
    let size = cube.size() as i32;
    let bytes: Vec<u8> = data.iter().flat_map(|x| x.to_ne_bytes()).collect();
    unsafe {
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(cube.raw()));
        gl.tex_sub_image_2d(
            face.gl_target(),
            0,
            0,
            0,
            size,
            size,
            glow::RGBA,
            glow::FLOAT,
            glow::PixelUnpackData::Slice(Some(&bytes)),
        );
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, None);
    }
}

/// Every level of every face, as the half floats stored (read back as f32).
fn levels(gl: &Gl, cube: &CubeMap) -> Vec<Vec<f32>> {
    let count = 32 - cube.size().leading_zeros();
    let mut all = Vec::new();
    unsafe {
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(cube.raw()));
        for face in CubeFace::ALL {
            for level in 0..count {
                let s = (cube.size() >> level).max(1) as usize;
                let mut bytes = vec![0u8; s * s * 16];
                gl.get_tex_image(
                    face.gl_target(),
                    level as i32,
                    glow::RGBA,
                    glow::FLOAT,
                    glow::PixelPackData::Slice(Some(&mut bytes)),
                );
                let texels = bytes
                    .chunks_exact(4)
                    .map(|b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]))
                    .collect();
                all.push(texels);
            }
        }
        gl.bind_texture(glow::TEXTURE_CUBE_MAP, None);
    }
    all
}

#[test]
fn rebuilding_some_faces_matches_rebuilding_the_whole_map() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        for size in [64, 48] {
            let count = (32 - u32::leading_zeros(size)) as usize;
            let rebuilt = [CubeFace::PosX, CubeFace::NegZ];
            // `partial` starts like `whole`, then only two faces change and are rebuilt;
            // `whole` gets the same faces and glGenerateMipmap.
            let partial = CubeMap::empty_mipmapped(gl, size, TextureFormat::Rgba16F).unwrap();
            let whole = CubeMap::empty_mipmapped(gl, size, TextureFormat::Rgba16F).unwrap();
            for cube in [&partial, &whole] {
                for face in CubeFace::ALL {
                    upload(gl, cube, face, &pattern(size, face.index() as u32));
                }
                cube.generate_mipmaps();
            }
            let before = levels(gl, &partial);
            for face in rebuilt {
                let data = pattern(size, 100 + face.index() as u32);
                upload(gl, &partial, face, &data);
                upload(gl, &whole, face, &data);
            }
            partial.generate_face_mipmaps(&rebuilt).unwrap();
            whole.generate_mipmaps();
            let (after, expected) = (levels(gl, &partial), levels(gl, &whole));
            for face in CubeFace::ALL {
                for level in 0..count {
                    let k = face.index() * count + level;
                    assert!(
                        after[k] == expected[k],
                        "{backend:?} {size}²: face {} level {level} differs from glGenerateMipmap",
                        face.label()
                    );
                    if !rebuilt.contains(&face) {
                        assert!(
                            after[k] == before[k],
                            "{backend:?}: face {} touched",
                            face.label()
                        );
                    } else if level > 0 {
                        assert!(
                            after[k] != before[k],
                            "{backend:?}: face {} level {level} not rebuilt",
                            face.label()
                        );
                    }
                }
            }
            println!("{backend:?} {size}²: faces +X and -Z rebuilt at {} levels, bit-identical to glGenerateMipmap; the other four untouched", count - 1);
        }
    }
}

#[test]
fn three_maps_downsampled_in_one_pass_match_glgeneratemipmap() {
    use framework::render::{CubeDownsample, DownsampleTargets};
    use std::rc::Rc;
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let mut r = framework::Renderer::new(&ctx).unwrap();
        let pass = CubeDownsample::new(gl, &framework::shader_dir()).unwrap();
        let size = 32;
        // The lookup maps' formats: RGBA8 and two RGBA16F.
        let formats = [
            TextureFormat::Rgba8,
            TextureFormat::Rgba16F,
            TextureFormat::Rgba16F,
        ];
        let make = |k: usize| Rc::new(CubeMap::empty_mipmapped(gl, size, formats[k]).unwrap());
        let maps = [make(0), make(1), make(2)];
        let expected: Vec<Rc<CubeMap>> = (0..3).map(make).collect();
        for (m, (a, b)) in maps.iter().zip(&expected).enumerate() {
            for face in CubeFace::ALL {
                // In 0..1, so that RGBA8 holds it.
                let data: Vec<f32> = pattern(size, 10 * m as u32 + face.index() as u32)
                    .iter()
                    .map(|x| x / 8.0)
                    .collect();
                upload(gl, a, face, &data);
                upload(gl, b, face, &data);
            }
            b.generate_mipmaps();
        }
        let targets = DownsampleTargets::new(gl, maps.clone()).unwrap();
        pass.run(&mut r, &targets, &CubeFace::ALL).unwrap();
        // Per map, the largest difference from glGenerateMipmap over every face and level.
        let worst: Vec<f32> = maps
            .iter()
            .zip(&expected)
            .map(|(a, b)| {
                let (got, want) = (levels(gl, a), levels(gl, b));
                got.iter()
                    .flatten()
                    .zip(want.iter().flatten())
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f32::max)
            })
            .collect();
        println!(
            "{backend:?} {size}²: three maps' mip chains in one pass a face and level; largest \
             difference from glGenerateMipmap: RGBA8 {:.4} ({:.1} levels of 255), RGBA16F {:.1e} \
             and {:.1e}",
            worst[0],
            worst[0] * 255.0,
            worst[1],
            worst[2]
        );
        // The half floats exactly (a bilinear sample at the corner of four texels is their
        // mean); the 8-bit map within 4 levels: llvmpipe filters it in 8-bit fixed
        // point, a rounding a level, compounded down the chain.
        assert!(worst[1] == 0.0 && worst[2] == 0.0, "{backend:?}: {worst:?}");
        assert!(worst[0] <= 4.0 / 255.0, "{backend:?}: {worst:?}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
