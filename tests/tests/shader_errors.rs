//! A compile error inside an included file is reported with that file and line, on both
//! backends; so is an error after an include (the `#line` directive resumes correctly).

use framework::{Error, ShaderProgram};
use integration_tests::{context, output_dir, BACKENDS};

fn write(dir: &std::path::Path, name: &str, text: &str) {
    std::fs::create_dir_all(dir.join(name).parent().unwrap()).unwrap();
    std::fs::write(dir.join(name), text).unwrap();
}

#[test]
fn errors_name_the_real_file_and_line() {
    let dir = output_dir().join("shader_errors");
    write(
        &dir,
        "ok.vs",
        "layout(location = 0) in vec3 Vertex;\nvoid main() { gl_Position = vec4(Vertex, 1.0); }\n",
    );
    write(
        &dir,
        "lib/helper.glsl",
        "// helper\nfloat helper(float x)\n{\n    return x * undefined_name;\n}\n",
    );
    write(
        &dir,
        "in_include.fs",
        "#include \"lib/helper.glsl\"\nout vec4 C;\nvoid main() { C = vec4(helper(1.0)); }\n",
    );
    write(
        &dir,
        "after_include.fs",
        "#include \"lib/fine.glsl\"\nout vec4 C;\n\nvoid main() { C = vec4(fine(1.0)) + oops; }\n",
    );
    write(
        &dir,
        "lib/fine.glsl",
        "float fine(float x)\n{\n    return x;\n}\n",
    );
    for backend in BACKENDS {
        let ctx = context(backend);
        let vs = dir.join("ok.vs");
        let err = ShaderProgram::from_files(ctx.gl(), "t", &vs, &dir.join("in_include.fs"), "")
            .err()
            .expect("must fail");
        match &err {
            Error::ShaderCompile { file, line, .. } => {
                assert!(file.ends_with("lib/helper.glsl"), "{backend:?}: {err}");
                assert_eq!(*line, 4, "{backend:?}: {err}");
            }
            other => panic!("{backend:?}: wrong error {other}"),
        }
        let text = err.to_string();
        assert!(
            text.contains("helper.glsl:4:") && text.contains("undefined_name"),
            "{text}"
        );

        let err = ShaderProgram::from_files(ctx.gl(), "t", &vs, &dir.join("after_include.fs"), "")
            .err()
            .expect("must fail");
        match &err {
            Error::ShaderCompile { file, line, .. } => {
                assert!(file.ends_with("after_include.fs"), "{backend:?}: {err}");
                assert_eq!(*line, 4, "{backend:?}: {err}");
            }
            other => panic!("{backend:?}: wrong error {other}"),
        }
        let missing = ShaderProgram::load(
            ctx.gl(),
            &framework::SourceDir::disk(&dir),
            "does_not_exist",
            "",
        )
        .err()
        .unwrap()
        .to_string();
        assert!(missing.contains("does_not_exist.vs"), "{missing}");
    }
}
