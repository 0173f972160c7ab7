//! Broken shaders and assets: errors name the file (and line); a shader reload that fails
//! keeps the last good program running.

use bubbles::cli::scene;
use bubbles::render::app::{load_gradient, BubblesApp};
use integration_tests::{context, output_dir, BACKENDS};
use std::path::Path;

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

#[test]
fn a_failed_shader_reload_keeps_the_last_good_program() {
    let ctx = context(BACKENDS[0]);
    let dir = output_dir().join("reload_shaders");
    let _ = std::fs::remove_dir_all(&dir);
    copy_dir(&integration_tests::repo_root().join("shaders"), &dir);
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height, s.render.cube_size) = (96, 54, 8);
    // Without inter-reflections every frame at the same time is the same image.
    s.render.reflect_bubbles = false;
    let mut app = BubblesApp::with_shader_dir(&ctx, s, framework::SourceDir::disk(&dir)).unwrap();
    let before = app.render_image().unwrap();

    let fs = dir.join("bubbles/bubble.fs");
    let good = std::fs::read_to_string(&fs).unwrap();
    let broken = good.replacen(
        "void main()\n{",
        "void main()\n{\n    float oops = undefined_thing;",
        1,
    );
    let line = broken
        .lines()
        .position(|l| l.contains("undefined_thing"))
        .unwrap()
        + 1;
    std::fs::write(&fs, &broken).unwrap();
    let err = app.reload_shaders().unwrap_err().to_string();
    println!("reload error: {err}");
    assert!(
        err.contains(&format!("bubble.fs:{line}:")),
        "names file and line {line}: {err}"
    );
    let after = app.render_image().unwrap();
    assert!(
        before == after,
        "the last good program still draws the same image"
    );

    // A broken include is reported in the included file.
    std::fs::write(&fs, &good).unwrap();
    let noise = dir.join("bubbles/common/simplex_noise.glsl");
    let text = std::fs::read_to_string(&noise).unwrap();
    std::fs::write(
        &noise,
        text.replacen(
            "vec4 snoise_permute(vec4 x)\n{",
            "vec4 snoise_permute(vec4 x)\n{\n    nonsense;",
            1,
        ),
    )
    .unwrap();
    let err = app.reload_shaders().unwrap_err().to_string();
    assert!(err.contains("simplex_noise.glsl:"), "{err}");
    std::fs::write(&noise, text).unwrap();
    app.reload_shaders().unwrap();
    assert!(
        app.render_image().unwrap() == before,
        "reloaded from good files: the same image"
    );

    // A missing shader file.
    std::fs::remove_file(dir.join("bubbles/bubble.vs")).unwrap();
    let err = app.reload_shaders().unwrap_err().to_string();
    assert!(err.contains("bubble.vs"), "{err}");
}

#[test]
fn bad_gradient_files_are_errors_naming_the_file() {
    let ctx = context(BACKENDS[0]);
    let d = output_dir().join("bad_gradient");
    std::fs::create_dir_all(&d).unwrap();
    let missing = d.join("missing.png");
    let corrupt = d.join("corrupt.png");
    std::fs::write(&corrupt, b"\x89PNG\r\n\x1a\nnot really").unwrap();
    let wrong = d.join("wrong_size.png");
    image::RgbaImage::new(64, 64).save(&wrong).unwrap();
    for path in [&missing, &corrupt, &wrong] {
        let err = load_gradient(ctx.gl(), path)
            .err()
            .expect("must fail")
            .to_string();
        println!("bad asset: {err}");
        assert!(err.contains(path.to_str().unwrap()), "{err}");
    }
    let shipped = integration_tests::repo_root().join("assets/thin_film_gradient.png");
    assert!(load_gradient(ctx.gl(), &shipped).is_ok());
    assert!(bubbles::render::app::load_shipped_gradient(ctx.gl()).is_ok());
}
