//! Rebuilding the mip chain of some faces of a cube map against `glGenerateMipmap` of the
//! whole map, on both backends: by blits (`CubeMap::generate_face_mipmaps`) and by the
//! layered pass a time-sliced capture runs over its radiance and lookup maps
//! (`CubeDownsample`); the rebuilt faces bit-identical at every level (the 8-bit map
//! within a rounding), the others left alone.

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
fn four_maps_downsampled_in_one_layered_pass_match_glgeneratemipmap() {
    use framework::render::{CubeDownsample, DownsampleTargets};
    use std::rc::Rc;
    // A probe's maps: the radiance (RGBA16F) and its lookup maps (RGBA8, two RGBA16F).
    let formats = [
        TextureFormat::Rgba16F,
        TextureFormat::Rgba8,
        TextureFormat::Rgba16F,
        TextureFormat::Rgba16F,
    ];
    let rebuilt = [CubeFace::PosX, CubeFace::NegY, CubeFace::NegZ];
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let mut r = framework::Renderer::new(&ctx).unwrap();
        let pass = CubeDownsample::new(gl, &framework::shader_dir()).unwrap();
        for size in [32, 48] {
            let count = (32 - u32::leading_zeros(size)) as usize;
            let make = |k: usize| Rc::new(CubeMap::empty_mipmapped(gl, size, formats[k]).unwrap());
            let maps: Vec<Rc<CubeMap>> = (0..4).map(make).collect();
            let expected: Vec<Rc<CubeMap>> = (0..4).map(make).collect();
            // In 0..1, so that RGBA8 holds it.
            let data = |m: usize, face: CubeFace, seed: u32| -> Vec<f32> {
                pattern(size, seed + 10 * m as u32 + face.index() as u32)
                    .iter()
                    .map(|x| x / 8.0)
                    .collect()
            };
            // Both start from one pattern with full chains; then three faces get new
            // level-0 data: `maps` rebuilds them with the pass, `expected` with
            // glGenerateMipmap.
            for (m, (a, b)) in maps.iter().zip(&expected).enumerate() {
                for face in CubeFace::ALL {
                    upload(gl, a, face, &data(m, face, 0));
                    upload(gl, b, face, &data(m, face, 0));
                }
                a.generate_mipmaps();
                b.generate_mipmaps();
            }
            let before: Vec<Vec<Vec<f32>>> = maps.iter().map(|a| levels(gl, a)).collect();
            for (m, (a, b)) in maps.iter().zip(&expected).enumerate() {
                for face in rebuilt {
                    upload(gl, a, face, &data(m, face, 100));
                    upload(gl, b, face, &data(m, face, 100));
                }
                b.generate_mipmaps();
            }
            let targets = DownsampleTargets::new(gl, maps.clone()).unwrap();
            let draws = r.stats().draw_calls;
            pass.run(&mut r, &targets, &rebuilt).unwrap();
            assert_eq!(
                r.stats().draw_calls - draws,
                count as u32 - 1,
                "{backend:?} {size}²: one draw a level for all faces and maps"
            );
            // Per map, the largest difference from glGenerateMipmap over the rebuilt
            // faces at every level; the other faces must be untouched.
            let mut worst = [0.0f32; 4];
            for (m, (a, b)) in maps.iter().zip(&expected).enumerate() {
                let (got, want) = (levels(gl, a), levels(gl, b));
                for face in CubeFace::ALL {
                    for level in 0..count {
                        let k = face.index() * count + level;
                        if rebuilt.contains(&face) {
                            let d = integration_tests::largest(
                                got[k].iter().zip(&want[k]).map(|(x, y)| (x - y).abs()),
                            );
                            worst[m] = integration_tests::largest([worst[m], d]);
                        } else {
                            assert!(
                                got[k] == before[m][k],
                                "{backend:?} {size}²: map {m} face {} level {level} touched",
                                face.label()
                            );
                        }
                    }
                }
            }
            println!(
                "{backend:?} {size}²: four maps' mip chains of three faces in one layered draw a \
                 level ({} draws); largest difference from glGenerateMipmap: RGBA16F {:.1e}, \
                 RGBA8 {:.4} ({:.1} levels of 255), RGBA16F {:.1e} and {:.1e}; the other faces \
                 untouched",
                count - 1,
                worst[0],
                worst[1],
                worst[1] * 255.0,
                worst[2],
                worst[3]
            );
            // The half floats exactly at a power of two (a bilinear sample at the corner
            // of four texels is their mean); at 48², whose chain has an odd level (3 →
            // 1), within one rounding of a half float below 1 (2⁻¹¹: the two filter that
            // level differently). The 8-bit map within 4 levels: llvmpipe filters it in
            // 8-bit fixed point, a rounding a level, compounded down the chain.
            let half_floats = [worst[0], worst[2], worst[3]];
            let bound = if size.is_power_of_two() {
                0.0
            } else {
                1.0 / 2048.0
            };
            assert!(
                half_floats.iter().all(|&d| d <= bound),
                "{backend:?} {size}²: {worst:?}"
            );
            assert!(worst[1] <= 4.0 / 255.0, "{backend:?} {size}²: {worst:?}");
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn downsample_targets_refuse_maps_they_cannot_write_in_one_pass() {
    use framework::render::{DownsampleTargets, MAX_DOWNSAMPLED_MAPS};
    use std::rc::Rc;
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let map =
            |size| Rc::new(CubeMap::empty_mipmapped(gl, size, TextureFormat::Rgba16F).unwrap());
        let refused = |maps: Vec<Rc<CubeMap>>| match DownsampleTargets::new(gl, maps) {
            Ok(_) => panic!("{backend:?}: accepted"),
            Err(e) => e.to_string(),
        };
        let none = refused(vec![]);
        assert!(none.contains("no maps"), "{backend:?}: {none}");
        let mixed = refused(vec![map(32), map(16)]);
        assert!(
            mixed.contains("32²") && mixed.contains("16²"),
            "{backend:?}: {mixed}"
        );
        let many = refused((0..=MAX_DOWNSAMPLED_MAPS).map(|_| map(16)).collect());
        assert!(many.contains("at most 4"), "{backend:?}: {many}");
        println!("{backend:?}: refused with {none:?}, {mixed:?}, {many:?}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
