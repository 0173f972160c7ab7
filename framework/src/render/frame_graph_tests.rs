//! The frame graph's culling and execution, on passes that log their names.

use super::kinds::*;
use super::*;

type Log = Vec<&'static str>;
type Graph<'a> = FrameGraph<'a, Log, ()>;

fn pass<'a>(name: &'static str) -> impl FnOnce(&mut Log) -> Result<(), ()> + 'a {
    move |log: &mut Log| {
        log.push(name);
        Ok(())
    }
}

#[test]
fn unread_passes_are_culled_transitively_and_only_kept_ones_execute() {
    let mut g = Graph::new();
    let scene = g.import::<Scene>("scene");
    let cap_a = g.add_pass(
        "capture a",
        |b| {
            b.read(scene);
            b.create::<Reflection>("reflection a")
        },
        pass("capture a"),
    );
    g.add_pass(
        "capture b",
        |b| {
            b.read(scene);
            b.create::<Reflection>("reflection b")
        },
        pass("capture b"),
    );
    let gbuf = g.add_pass(
        "gbuffer",
        |b| b.create::<GBuffer>("gbuffer"),
        pass("gbuffer"),
    );
    let light = g.add_pass(
        "lights",
        |b| {
            b.read(gbuf);
            b.create::<LightAccumulation>("light")
        },
        pass("lights"),
    );
    let hdr = g.add_pass(
        "composite",
        |b| {
            b.read(gbuf);
            b.read(light);
            b.create::<Hdr>("hdr")
        },
        pass("composite"),
    );
    let hdr2 = g.add_pass(
        "bubbles",
        |b| {
            b.read(hdr);
            b.read(cap_a);
            b.write(hdr)
        },
        pass("bubbles"),
    );
    g.add_pass(
        "debug view",
        |b| {
            b.read(gbuf);
            b.create::<Output>("debug image")
        },
        pass("debug view"),
    );
    g.add_pass(
        "tonemap",
        |b| {
            b.read(hdr2);
            let out = b.create::<Output>("image");
            b.present(out)
        },
        pass("tonemap"),
    );
    let mut log = Log::new();
    let report = g.execute(&mut log).unwrap();
    assert_eq!(
        log,
        [
            "capture a",
            "gbuffer",
            "lights",
            "composite",
            "bubbles",
            "tonemap"
        ]
    );
    assert_eq!(report.ran, log, "the report is what executed");
    assert_eq!(report.skipped_for(SkipReason::Unread), 2);
    assert!(!report.ran("capture b") && !report.ran("debug view"));
}

#[test]
fn a_version_read_by_nobody_does_not_keep_the_passes_before_it() {
    // Bubbles write a second version of hdr; the output reads the first: the
    // bubbles are culled, the composite is not.
    let mut g = Graph::new();
    let hdr = g.add_pass("composite", |b| b.create::<Hdr>("hdr"), pass("composite"));
    g.add_pass(
        "bubbles",
        |b| {
            b.read(hdr);
            b.write(hdr)
        },
        pass("bubbles"),
    );
    g.add_pass(
        "tonemap",
        |b| {
            b.read(hdr);
            let out = b.create::<Output>("image");
            b.present(out)
        },
        pass("tonemap"),
    );
    let mut log = Log::new();
    g.execute(&mut log).unwrap();
    assert_eq!(log, ["composite", "tonemap"]);
}

#[test]
fn up_to_date_passes_do_not_run_and_do_not_pull_their_inputs() {
    let mut g = Graph::new();
    let scene = g.add_pass("upload", |b| b.create::<Scene>("scene"), pass("upload"));
    let reflection = g.add_pass(
        "capture",
        |b| {
            b.read(scene);
            b.up_to_date();
            b.create::<Reflection>("reflection")
        },
        pass("capture"),
    );
    let capture = g.last_pass().unwrap();
    g.add_pass(
        "bubbles",
        |b| {
            b.read(reflection);
            let out = b.create::<Output>("image");
            b.present(out)
        },
        pass("bubbles"),
    );
    g.compile();
    assert!(!g.runs(capture));
    let mut log = Log::new();
    let report = g.execute(&mut log).unwrap();
    assert_eq!(log, ["bubbles"]);
    assert_eq!(report.skipped_for(SkipReason::UpToDate), 1);
    assert_eq!(report.skipped_for(SkipReason::Unread), 1, "the upload");
}

#[test]
fn an_error_stops_the_frame() {
    let mut g = FrameGraph::<Log, &str>::new();
    g.add_pass(
        "fails",
        |b| {
            let out = b.create::<Output>("image");
            b.present(out)
        },
        |_| Err("no"),
    );
    g.add_pass(
        "after",
        |b| {
            let out = b.create::<Output>("second");
            b.present(out)
        },
        |log: &mut Log| {
            log.push("after");
            Ok(())
        },
    );
    let mut log = Log::new();
    assert_eq!(g.execute(&mut log), Err("no"));
    assert!(log.is_empty());
}
