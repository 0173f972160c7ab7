//! The panel driven as a user drives it, through egui's own test harness (egui_kittest:
//! widgets found by their accessible names, values set and buttons clicked through
//! egui's input), without a window or GL.

use super::*;
use crate::cli::scene;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

struct State {
    panel: Panel,
    scene: Scene,
    actions: Vec<Action>,
}

fn harness<'a>() -> Harness<'a, State> {
    let state = State {
        panel: Panel::new(true, PathBuf::from("saved.toml")),
        scene: scene::load_default().unwrap(),
        actions: Vec::new(),
    };
    Harness::builder()
        .with_size([420.0, 1400.0])
        .build_ui_state(
            |ui, state: &mut State| {
                let shown = Shown {
                    scene: &state.scene,
                    stats: FrameStats::default(),
                    passes: &[],
                    memory_estimate: 20 << 20,
                    camera_speed: 3.0,
                    target_fps: Some(30.0),
                };
                let actions = state.panel.show(ui, &shown);
                // The demo runs what it is given; here the scene simply becomes it.
                for a in &actions {
                    if let Action::Apply(s) = a {
                        state.scene = (**s).clone();
                    }
                }
                state.actions.extend(actions);
            },
            state,
        )
}

fn applied(state: &State) -> Vec<&Scene> {
    state
        .actions
        .iter()
        .filter_map(|a| match a {
            Action::Apply(s) => Some(&**s),
            _ => None,
        })
        .collect()
}

#[test]
fn a_typed_value_in_range_runs_and_one_out_of_range_is_refused_with_the_files_message() {
    let mut h = harness();
    h.run();
    h.get_by_label("exposure").set_value_accesskit(2.5);
    h.run();
    assert_eq!(h.state().scene.render.exposure, 2.5);
    assert_eq!(applied(h.state()).len(), 1);
    // 2000 nm is beyond the film's range in a scene file; the panel says so and the
    // scene runs on as it was.
    h.get_by_label("film top, nm").set_value_accesskit(2000.0);
    h.run();
    let state = h.state();
    assert_eq!(applied(state).len(), 1, "nothing more applied");
    let error = state.panel.error.clone().unwrap_or_default();
    assert!(
        error.contains("film.top_nm") && error.contains("1500"),
        "{error}"
    );
    assert!(state.scene.bubbles.iter().all(|b| b.film.top_nm <= 1500.0));
    h.get_by_label_contains("refused: ");
}

#[test]
fn the_preset_the_bubble_count_and_save_reach_the_demo() {
    let mut h = harness();
    h.run();
    h.get_by_label("preset").click();
    h.run();
    h.get_by_label("adaptive").click();
    h.run();
    let adaptive = ReflectionSettings::preset("adaptive", 128).unwrap();
    assert_eq!(h.state().scene.reflections, adaptive);
    // Its knobs appear; a changed one is no preset any more.
    h.get_by_label("capture share").set_value_accesskit(0.5);
    h.run();
    assert!(matches!(
        h.state().scene.reflections.schedule,
        Schedule::Adaptive { budget_share, .. } if budget_share == 0.5
    ));
    h.get_by_label("bubbles").set_value_accesskit(20.0);
    h.run();
    assert_eq!(h.state().scene.bubbles.len(), 20);
    h.get_by_label("Save").click();
    h.run();
    assert!(h
        .state()
        .actions
        .contains(&Action::Save(PathBuf::from("saved.toml"))));
}

use crate::reflections::settings::ReflectionSettings;

#[test]
fn the_frame_target_reaches_the_demo_and_an_impossible_one_is_refused() {
    let mut h = harness();
    h.run();
    let field = "frame target, fps (0: none)";
    h.get_by_label(field).set_value_accesskit(20.0);
    h.run();
    h.get_by_label(field).set_value_accesskit(0.0);
    h.run();
    h.get_by_label(field).set_value_accesskit(5000.0);
    h.run();
    let state = h.state();
    let targets: Vec<&Action> = state
        .actions
        .iter()
        .filter(|a| matches!(a, Action::TargetFps(_)))
        .collect();
    assert_eq!(
        targets,
        [&Action::TargetFps(Some(20.0)), &Action::TargetFps(None)]
    );
    let error = state.panel.error.clone().unwrap_or_default();
    assert!(
        error.contains("frame target") && error.contains("1000"),
        "{error}"
    );
}

#[test]
fn the_panel_says_how_much_of_the_window_it_leaves_visible() {
    // Nothing is known before the panel was shown.
    let unshown = Panel::new(true, PathBuf::from("saved.toml"));
    assert_eq!(unshown.leaves_visible((420, 1400)), None);
    let mut h = harness();
    h.run();
    let (x, y, w, height) = h.state().panel.leaves_visible((420, 1400)).unwrap();
    // Its default width (290 points at one pixel a point) and a few pixels of frame.
    assert!((290..320).contains(&x), "the panel reaches {x} px");
    assert_eq!((y, x + w, height), (0, 420, 1400));
    // A window narrower than the panel is all covered.
    assert_eq!(
        h.state().panel.leaves_visible((200, 100)),
        Some((200, 0, 0, 100))
    );
    // Closed, it covers nothing.
    h.state_mut().panel.open = false;
    assert_eq!(h.state().panel.leaves_visible((420, 1400)), None);
}

#[test]
fn a_drag_in_the_view_keeps_the_panels_edge_and_dragging_the_edge_forgets_it() {
    let mut h = harness();
    h.run();
    let known = h.state().panel.leaves_visible((420, 1400));
    let (x, ..) = known.unwrap();
    // Looking around: a drag that starts in the view, right of the panel.
    h.hover_at(egui::pos2(400.0, 700.0));
    h.drag_at(egui::pos2(400.0, 700.0));
    h.hover_at(egui::pos2(380.0, 690.0));
    h.run();
    assert_eq!(h.state().panel.leaves_visible((420, 1400)), known);
    h.drop_at(egui::pos2(380.0, 690.0));
    h.run();
    // The panel's own edge, being dragged: where it will be is not known.
    let edge = egui::pos2(x as f32 - 1.0, 700.0);
    h.hover_at(edge);
    h.drag_at(edge);
    h.hover_at(egui::pos2(x as f32 - 40.0, 700.0));
    h.run();
    assert_eq!(h.state().panel.leaves_visible((420, 1400)), None);
    h.drop_at(egui::pos2(x as f32 - 40.0, 700.0));
    h.run();
    assert!(h.state().panel.leaves_visible((420, 1400)).is_some());
}
