//! The command line as a careless or hostile user meets it: every bad input is refused
//! with exit status 2 and a message that names what is wrong (file, line, column and
//! field where there is one), quickly, and **nothing is written**: the output folder
//! holds the same files afterwards, no temporary left behind, and a device, FIFO or
//! folder at the output path is still what it was. Then what must work: links,
//! permissions, long names, a binary moved away from the repository, `--help`.
//!
//! Long because it is a list of cases, one function each.

mod common;

use common::{dir, listing, p, run};
use std::os::unix::fs::FileTypeExt;
use std::process::Command;

struct Case {
    name: &'static str,
    args: Vec<String>,
    env: Vec<(&'static str, &'static str)>,
    /// Every one must appear in the error.
    mentions: Vec<String>,
}

fn case(name: &'static str, args: &[&str], mentions: &[&str]) -> Case {
    Case {
        name,
        args: args.iter().map(|s| s.to_string()).collect(),
        env: Vec::new(),
        mentions: mentions.iter().map(|s| s.to_string()).collect(),
    }
}

/// A valid scene: `render` settings, the default camera and `n` small bubbles (20 000
/// make about 1 MiB, 15 000 just under it).
fn many_bubbles(render: &str, n: usize) -> String {
    let mut text = format!("[render]\nwidth = 64\nheight = 36\n{render}\n");
    for i in 0..n {
        text.push_str(&format!(
            "[[bubble]]\ncenter = [{}, 1.5, {}]\nradius = 0.1\n\n",
            (i % 100) as f64 * 0.1 - 5.0,
            (i / 100) as f64 * 0.1 - 5.0
        ));
    }
    text
}

#[test]
fn every_bad_input_exits_2_with_its_reason_and_writes_nothing() {
    let d = dir("refused");
    let out = d.join("never.png");
    let o = p(&out).to_string();
    let write = |name: &str, text: &str| {
        let f = d.join(name);
        std::fs::write(&f, text).unwrap();
        f
    };
    let bad_scene = write(
        "bad.toml",
        "[render]\nwidth = 100\n\n[[bubble]]\ncenter = [0, 1, 0]\nradius = -2\n",
    );
    let long_preset = write(
        "long_preset.toml",
        &format!("[reflections]\npreset = \"{}\"\n", "x".repeat(1_000_000)),
    );
    let huge_scene = write("many_bubbles.toml", &many_bubbles("", 15_000));
    let near = write("near.toml", "[camera]\nnear = 1e-7\n");
    let big_cubes = write("big_cubes.toml", &many_bubbles("cube_size = 4096", 6));
    let fifo = d.join("fifo");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let out_dir = d.join("a folder");
    std::fs::create_dir(&out_dir).unwrap();
    let bad_lib = d.join("lib");
    std::fs::create_dir(&bad_lib).unwrap();
    std::fs::write(bad_lib.join("libOSMesa.so.8"), b"not a library").unwrap();
    let bad_lib = bad_lib.to_str().unwrap().to_string();
    // The output paths and scene files named in the cases below.
    let (bs, lp, hs, nr, bc, ff, od) = (
        p(&bad_scene),
        p(&long_preset),
        p(&huge_scene),
        p(&near),
        p(&big_cubes),
        p(&fifo),
        p(&out_dir),
    );
    let long_flag = "y".repeat(100_000);
    // A folder the command would create: refused input must not create it.
    let never_made = format!("{}/never-made", p(&d));
    let mut cases = vec![
        case(
            "bad scene value",
            &["render", "--scene", bs, "--out", &o],
            &["bad.toml:6:10", "bubble[0].radius", "must be > 0"],
        ),
        case(
            "unknown mode",
            &["render", "--mode", "glossy", "--out", &o],
            &["invalid value 'glossy'", "--mode"],
        ),
        case(
            "missing scene",
            &["render", "--scene", "/nonexistent/s.toml", "--out", &o],
            &["/nonexistent/s.toml", "No such file"],
        ),
        case(
            "missing output folder",
            &["render", "--out", "/nonexistent-dir/x.png"],
            &["/nonexistent-dir/x.png", "folder /nonexistent-dir"],
        ),
        case(
            "output is /dev/null",
            &["render", "--out", "/dev/null"],
            &["/dev/null", "character device"],
        ),
        case(
            "output is a FIFO",
            &["render", "--out", ff],
            &["fifo", "named pipe (FIFO)"],
        ),
        case(
            "output is a folder",
            &["render", "--out", od],
            &["a folder", "is a folder"],
        ),
        case(
            "scene is /dev/zero",
            &["render", "--scene", "/dev/zero", "--out", &o],
            &["/dev/zero", "character device", "only regular files"],
        ),
        case(
            "scene is a FIFO with no writer",
            &["render", "--scene", ff, "--out", &o],
            &["fifo", "named pipe"],
        ),
        case(
            "scene is a pipe",
            &["render", "--scene", "/dev/stdin", "--out", &o],
            &["/dev/stdin", "named pipe"],
        ),
        case(
            "1 MB preset in a file",
            &["render", "--scene", lp, "--out", &o],
            &[
                "long_preset.toml:2:10",
                "reflections.preset",
                "more characters",
            ],
        ),
        case(
            "100 kB preset on the command line",
            &["render", "--reflections", &long_flag, "--out", &o],
            &["--reflections", "more characters"],
        ),
        case(
            "1 MB valid scene",
            &["render", "--scene", hs, "--out", &o],
            &[
                "many_bubbles.toml",
                "15000 cube maps",
                "memory budget of 2.00 GiB",
                "--memory-budget",
            ],
        ),
        case(
            "4096² cube maps",
            &["render", "--scene", bc, "--out", &o],
            &["big_cubes.toml", "cube maps at 4096²", "memory budget"],
        ),
        case(
            "16384x8192 image",
            &[
                "render", "--width", "16384", "--height", "8192", "--out", &o,
            ],
            &["main view 16384x8192", "4.01 GiB", "memory budget"],
        ),
        case(
            "16384² image",
            &[
                "render", "--width", "16384", "--height", "16384", "--out", &o,
            ],
            &["main view 16384x16384", "memory budget"],
        ),
        case(
            "tiny memory budget",
            &[
                "render",
                "--memory-budget",
                "16MiB",
                "--width",
                "2000",
                "--height",
                "2000",
                "--out",
                &o,
            ],
            &["memory budget of 16.0 MiB"],
        ),
        case(
            "memory budget not a size",
            &["render", "--memory-budget", "lots", "--out", &o],
            &["--memory-budget", "'lots' is not a size"],
        ),
        case(
            "near plane too near",
            &["render", "--scene", nr, "--out", &o],
            &["near.toml:2:8", "camera.near", "below 1e-6"],
        ),
        case(
            "zero frames",
            &["render", "--frames", "0", "--out", &o],
            &["--frames: 0 is out of range 1 ..= 100000"],
        ),
        case(
            "4294967295 frames",
            &["render", "--frames", "4294967295", "--out", &o],
            &["--frames: 4294967295 is out of range"],
        ),
        case(
            "time 1e308",
            &["render", "--time", "1e308", "--out", &o],
            &["--time: 1e308 is out of range 0 ..= 1000000000"],
        ),
        case(
            "width 0",
            &["render", "--width", "0", "--out", &o],
            &["--width: 0 is out of range 1 ..= 16384"],
        ),
        case(
            "world offset 1e13",
            &["render", "--world-offset", "1e13,0,0", "--out", &o],
            &["--world-offset", "1e13"],
        ),
        case(
            "bench with a bad scene",
            &["bench", "--quick", "--out-dir", p(&d), "--scene", bs],
            &["bad.toml:6:10", "bubble[0].radius", "must be > 0"],
        ),
        case(
            "bench --bubbles with --scene",
            &[
                "bench",
                "--quick",
                "--out-dir",
                p(&d),
                "--scene",
                bs,
                "--bubbles",
                "3",
            ],
            &["--bubbles sets the seeded scene's count"],
        ),
        case(
            "bench --mode",
            &["bench", "--quick", "--out-dir", p(&d), "--mode", "noise"],
            &["unexpected argument '--mode'"],
        ),
        case(
            "bench --noise",
            &[
                "bench",
                "--quick",
                "--out-dir",
                p(&d),
                "--noise",
                "mcewan2011",
            ],
            &["unexpected argument '--noise'"],
        ),
        case(
            "bench --time",
            &["bench", "--quick", "--out-dir", p(&d), "--time", "3"],
            &["unexpected argument '--time'"],
        ),
        case(
            "bench zero frames",
            &[
                "bench",
                "--quick",
                "--out-dir",
                p(&d),
                "--bench-frames",
                "0",
            ],
            &["--bench-frames: 0 is out of range"],
        ),
        case(
            "bench warm-up out of range",
            &[
                "bench",
                "--quick",
                "--out-dir",
                p(&d),
                "--warmup-frames",
                "100001",
            ],
            &["--warmup-frames: 100001 is out of range"],
        ),
        case(
            "bench with an unknown configuration",
            &[
                "bench",
                "--quick",
                "--out-dir",
                &never_made,
                "--configs",
                "fastest",
            ],
            &["--configs: unknown configuration 'fastest'"],
        ),
        case(
            "figures --mode",
            &["figures", "--out-dir", p(&d), "--mode", "noise"],
            &["unexpected argument '--mode'"],
        ),
        case(
            "gradient --width",
            &["gradient", "--out", &o, "--width", "0"],
            &["unexpected argument '--width'"],
        ),
        case(
            "window option before a subcommand",
            &["--mode", "noise", "render", "--out", &o],
            &["cannot be used with"],
        ),
        case(
            "gradient CSV into /proc",
            &["gradient", "--out", &o, "--csv", "/proc/x.csv"],
            &["/proc/x.csv"],
        ),
    ];
    let mut gallium = case(
        "GALLIUM_DRIVER=nonsense",
        &[
            "render",
            "--backend",
            "auto",
            "--width",
            "32",
            "--height",
            "18",
            "--out",
            &o,
        ],
        &[
            "no GL backend could be started",
            "egl:",
            "osmesa:",
            "GALLIUM_DRIVER=nonsense",
        ],
    );
    gallium.env.push(("GALLIUM_DRIVER", "nonsense"));
    cases.push(gallium);
    let mut corrupt = case(
        "corrupt libOSMesa",
        &["render", "--backend", "osmesa", "--out", &o],
        &[
            "libOSMesa.so.8 was found but cannot be loaded",
            "file too short",
        ],
    );
    corrupt
        .env
        .push(("LD_LIBRARY_PATH", Box::leak(bad_lib.into_boxed_str())));
    cases.push(corrupt);
    // Outputs are checked before the GL context: with no backend to be had, the error is
    // still about the output.
    let mut early = case(
        "folder at --out, checked first",
        &["render", "--backend", "osmesa", "--out", od],
        &["is a folder"],
    );
    early.env.push(("GALLIUM_DRIVER", "nonsense"));
    cases.push(early);

    let before = listing(&d);
    for c in &cases {
        let (o, took) = run(&c.args, &c.env);
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        // The error line (GL drivers may log warnings before it).
        let line = err
            .lines()
            .find(|l| l.starts_with("error:"))
            .unwrap_or("")
            .to_string();
        println!(
            "bad input {:>36}: {line} ({:.1} s)",
            c.name,
            took.as_secs_f64()
        );
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}: exit {:?}: {err}",
            c.name,
            o.status
        );
        assert!(!line.is_empty(), "{}: no error line in: {err}", c.name);
        for m in &c.mentions {
            assert!(
                err.contains(m.as_str()),
                "{}: expected '{m}' in: {err}",
                c.name
            );
        }
        assert!(err.len() < 2000, "{}: a {} byte message", c.name, err.len());
        assert!(
            !String::from_utf8_lossy(&o.stdout).contains("wrote"),
            "{}: wrote something",
            c.name
        );
        assert_eq!(listing(&d), before, "{}: the folder changed", c.name);
    }
    assert!(std::fs::metadata("/dev/null")
        .unwrap()
        .file_type()
        .is_char_device());
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    assert!(out_dir.is_dir() && listing(&out_dir).is_empty());
}
