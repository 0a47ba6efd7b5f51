//! The SVG and JSON exports read back: well-formed XML with one path per painted layer whose
//! coordinates are the deformed geometry's, and JSON whose numbers are the geometry's exactly.

use glam::Vec2;
use toonbend::export::{GeometryFile, frame_geometry, frame_svg};
use toonbend::geom::DeformedFrame;
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::rig2d::StrokeKind;
use toonbend::{Rig, SolveOptions};

use crate::support::root;

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

fn renderer<'r>(rig: &'r Rig, options: &SolveOptions) -> ClipRenderer<'r> {
    let settings = RenderSettings {
        width: 320,
        height: 240,
        ..RenderSettings::default()
    };
    ClipRenderer::new(rig, rig.default_clip().unwrap(), options, &settings).unwrap()
}

/// The subpaths of SVG path data written as `M x,y L x,y x,y ... Z`.
fn subpaths(d: &str) -> Vec<Vec<Vec2>> {
    let mut out: Vec<Vec<Vec2>> = Vec::new();
    for token in d.split_whitespace() {
        let (start, pair) = match token.strip_prefix('M') {
            Some(rest) => (true, rest),
            None => (false, token.strip_prefix('L').unwrap_or(token)),
        };
        if pair.is_empty() || pair == "Z" {
            continue;
        }
        let (x, y) = pair
            .split_once(',')
            .unwrap_or_else(|| panic!("not a point: {token}"));
        let p = Vec2::new(x.parse().unwrap(), y.parse().unwrap());
        if start {
            out.push(vec![p]);
        } else {
            out.last_mut().expect("a moveto first").push(p);
        }
    }
    out
}

/// The paths the PNG renderer paints for a frame, counted from the strokes: a limb (or a
/// group of joined limbs) its ink and its fill, a shape or line one path.
fn painted_layers(art: &DeformedFrame) -> usize {
    let mut n = 0;
    for (i, s) in art.strokes().iter().enumerate() {
        let starts_group = i == 0 || !s.joins_previous;
        n += match s.kind {
            StrokeKind::Limb if starts_group => {
                usize::from(s.style.ink.is_some()) + usize::from(s.style.fill.is_some())
            }
            StrokeKind::Limb => 0,
            StrokeKind::Shape => usize::from(s.style.fill.is_some() || s.style.ink.is_some()),
            StrokeKind::Line => usize::from(s.style.ink.or(s.style.fill).is_some()),
        };
    }
    n
}

#[test]
fn svg_is_well_formed_with_a_path_per_painted_layer_in_drawing_order() {
    let rig = walker();
    let r = renderer(&rig, &SolveOptions::default());
    for frame in [0, 5, r.frames() - 1] {
        let svg = frame_svg(&r, frame).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("frame {frame}: {e}"));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(root.tag_name().namespace(), Some("http://www.w3.org/2000/svg"));
        assert_eq!(
            (root.attribute("width"), root.attribute("height")),
            (Some("320"), Some("240"))
        );
        let character = doc
            .descendants()
            .find(|n| n.attribute("id") == Some("character"))
            .expect("a character group");
        let paths: Vec<_> = character.children().filter(|n| n.has_tag_name("path")).collect();
        let (_, _, art) = r.deform(frame).unwrap();
        assert_eq!(paths.len(), painted_layers(&art), "frame {frame}");
        // The walker's four limbs are each inked, then filled.
        let limbs = paths
            .iter()
            .filter(|p| matches!(p.attribute("class"), Some("ink" | "fill")));
        assert_eq!(limbs.count(), 8);
        // Drawing order: each path names the strokes the frame lists in that order.
        let mut named: Vec<&str> = paths
            .iter()
            .flat_map(|p| p.attribute("data-strokes").unwrap().split(", "))
            .collect();
        named.dedup();
        let order: Vec<&str> = art
            .strokes()
            .iter()
            .map(|s| rig.strokes()[s.stroke].name())
            .collect();
        assert_eq!(named, order);
    }
}

#[test]
fn the_svg_places_the_deformed_geometry_under_the_frames_transform() {
    let rig = walker();
    let r = renderer(&rig, &SolveOptions::default());
    let frame = 7;
    let svg = frame_svg(&r, frame).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let character = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("character"))
        .unwrap();
    let t = r.transform(frame);
    let matrix: Vec<f32> = character
        .attribute("transform")
        .unwrap()
        .trim_start_matches("matrix(")
        .trim_end_matches(')')
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect();
    let want = [t.sx, t.ky, t.kx, t.sy, t.tx, t.ty];
    for (got, want) in matrix.iter().zip(want) {
        assert!(
            (got - want).abs() <= 1e-5 * want.abs().max(1.0),
            "{matrix:?} vs {want:?}"
        );
    }

    // The first path is the first stroke's ink tube, point for point.
    let (_, _, art) = r.deform(frame).unwrap();
    let first = &art.strokes()[0];
    assert_eq!(first.kind, StrokeKind::Limb);
    let path = character.children().find(|n| n.has_tag_name("path")).unwrap();
    assert_eq!(path.attribute("class"), Some("ink"));
    let got = subpaths(path.attribute("d").unwrap());
    let want: Vec<&[Vec2]> = first.ink_body.runs().map(|(run, _)| run).collect();
    assert_eq!(got.len(), want.len());
    // Written to 0.005 px: a rounding of half that in world units.
    let tolerance = 0.005 / r.scale();
    for (g, w) in got.iter().zip(&want) {
        assert_eq!(g.len(), w.len());
        for (a, b) in g.iter().zip(w.iter()) {
            assert!(a.distance(*b) <= tolerance, "{a} vs {b}");
        }
    }

    // The ground line sits where the frame's transform puts the ground.
    let ground = doc
        .descendants()
        .find(|n| n.attribute("id") == Some("ground"))
        .unwrap();
    let y: f32 = ground.attribute("y").unwrap().parse().unwrap();
    let h: f32 = ground.attribute("height").unwrap().parse().unwrap();
    let at = t.sy * r.ground() + t.ty;
    assert!((y + 0.5 * h - at).abs() < 0.02, "{} vs {at}", y + 0.5 * h);
}

#[test]
fn stroke_names_are_escaped_and_read_back() {
    let rig = Rig::from_json(
        r##"{ "format": "toonbend/1", "fps": 24,
          "bones": [ { "name": "hip", "length": 1 },
                     { "name": "leg", "parent": "hip", "rotation": -90, "length": 40, "bend": { "front": 1 } } ],
          "strokes": [ { "name": "a<b & \"c\" 'd'", "bones": ["leg"], "kind": "line",
                         "path": "M0,0 L40,0", "ink": "#1d1a1f80" } ],
          "clips": { "still": { "frames": 2, "timelines": {} } } }"##,
    )
    .unwrap();
    let r = renderer(&rig, &SolveOptions::default());
    let svg = frame_svg(&r, 1).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let line = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("line"))
        .unwrap();
    assert_eq!(line.attribute("data-strokes"), Some("a<b & \"c\" 'd'"));
    assert_eq!(line.attribute("stroke"), Some("#1d1a1f"));
    let opacity: f32 = line.attribute("stroke-opacity").unwrap().parse().unwrap();
    assert!((opacity - 128.0 / 255.0).abs() < 1e-3);
}

#[test]
fn json_round_trips_the_geometry_exactly() {
    let rig = walker();
    let r = renderer(&rig, &SolveOptions::default());
    let frame = 9;
    let mut file = GeometryFile::new(&r);
    file.frames.push(frame_geometry(&r, frame).unwrap());
    let text = serde_json::to_string(&file).unwrap();
    let back: GeometryFile = serde_json::from_str(&text).unwrap();
    assert_eq!(back, file);

    // The numbers are the deformed frame's and the solve's, bit for bit.
    let (pose, _, art) = r.deform(frame).unwrap();
    let f = &back.frames[0];
    assert_eq!(f.strokes.len(), art.strokes().len());
    for (g, s) in f.strokes.iter().zip(art.strokes()) {
        assert_eq!(g.name, rig.strokes()[s.stroke].name());
        let runs: Vec<Vec<[f32; 2]>> = s
            .centreline
            .runs()
            .map(|(run, _)| run.iter().map(|p| p.to_array()).collect())
            .collect();
        assert_eq!(
            g.centreline.iter().map(|r| r.points.clone()).collect::<Vec<_>>(),
            runs
        );
        if s.kind == StrokeKind::Limb {
            let body: Vec<Vec<[f32; 2]>> = s
                .body
                .runs()
                .map(|(run, _)| run.iter().map(|p| p.to_array()).collect())
                .collect();
            assert_eq!(g.fill_polygons, body, "{}", g.name);
            assert_eq!(g.ink_polygons.len(), s.ink_body.run_count());
        }
    }
    for (b, id) in f.bones.iter().zip(rig.bone_ids()) {
        assert_eq!(b.start, pose.bone(id).start.to_array());
        let bend = r.bends().get(frame, id).map(|c| c.bend.to_degrees());
        assert_eq!(b.bend, bend, "{}", b.name);
    }
    assert!(
        f.bones.iter().any(|b| b.bend.is_some_and(|d| d.abs() > 1.0)),
        "frame {frame} bends"
    );
    let t = r.transform(frame);
    assert_eq!(f.to_canvas, [t.sx, t.ky, t.kx, t.sy, t.tx, t.ty]);
    assert_eq!(back.canvas.width, 320);
    assert_eq!(back.y_axis, "up");
}

#[test]
fn straight_geometry_keeps_the_joints_and_drops_every_bend() {
    let rig = walker();
    let bent = renderer(&rig, &SolveOptions::default());
    let straight = renderer(
        &rig,
        &SolveOptions {
            straight: true,
            ..SolveOptions::default()
        },
    );
    let frame = 4;
    let (b, s) = (
        frame_geometry(&bent, frame).unwrap(),
        frame_geometry(&straight, frame).unwrap(),
    );
    assert!(GeometryFile::new(&straight).straight && !GeometryFile::new(&bent).straight);
    assert_eq!(b.to_canvas, s.to_canvas, "one framing for straight and bent");
    for (x, y) in b.bones.iter().zip(&s.bones) {
        assert_eq!((x.start, x.end), (y.start, y.end), "{}", x.name);
        assert!(y.bend.is_none_or(|d| d == 0.0), "{}: {:?}", y.name, y.bend);
    }
    let limbs_differ = b
        .strokes
        .iter()
        .zip(&s.strokes)
        .filter(|(x, y)| x.kind == "limb" && x.fill_polygons != y.fill_polygons)
        .count();
    assert!(limbs_differ >= 2, "only {limbs_differ} limbs bend");
    assert_ne!(
        frame_svg(&bent, frame).unwrap(),
        frame_svg(&straight, frame).unwrap()
    );
}

#[test]
fn the_export_doc_example_reads_and_names_every_field_a_real_file_has() {
    let doc = std::fs::read_to_string(root().join("docs/export.md")).unwrap();
    let start = doc.find("```json\n").expect("docs/export.md has a json block") + 8;
    let end = start + doc[start..].find("```").unwrap();
    let example: GeometryFile =
        serde_json::from_str(&doc[start..end]).unwrap_or_else(|e| panic!("docs/export.md example: {e}"));
    assert_eq!(example.format, toonbend::export::GEOMETRY_FORMAT);
    assert_eq!(example.frames[0].strokes[0].kind, "limb");

    // Every key of a real file (bends, hyperextension and limb widths included) is documented.
    let rig = walker();
    let r = renderer(&rig, &SolveOptions::default());
    let mut file = GeometryFile::new(&r);
    file.frames = (0..r.frames()).map(|t| frame_geometry(&r, t).unwrap()).collect();
    let value = serde_json::to_value(&file).unwrap();
    let mut keys = std::collections::BTreeSet::new();
    let mut stack = vec![&value];
    while let Some(v) = stack.pop() {
        match v {
            serde_json::Value::Object(m) => {
                keys.extend(m.keys().cloned());
                stack.extend(m.values());
            }
            serde_json::Value::Array(a) => stack.extend(a),
            _ => {}
        }
    }
    assert!(
        keys.contains("hyperextended") && keys.contains("width"),
        "{keys:?}"
    );
    for key in keys {
        assert!(
            doc.contains(&format!("`{key}`")),
            "docs/export.md does not document `{key}`"
        );
    }
}

/// Frame `frame`'s SVG rasterized by resvg, an SVG renderer of its own, as straight RGBA.
fn svg_pixels(svg: &str) -> image::RgbaImage {
    let tree = resvg::usvg::Tree::from_str(svg, &resvg::usvg::Options::default()).unwrap();
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    image::RgbaImage::from_fn(size.width(), size.height(), |x, y| {
        let c = pixmap.pixel(x, y).unwrap().demultiply();
        image::Rgba([c.red(), c.green(), c.blue(), c.alpha()])
    })
}

#[test]
fn the_svg_painter_and_the_pixmap_painter_draw_the_same_frame() {
    use toonbend::geom::SpeedLineSettings;
    use toonbend::render::Overlays;

    let rig = walker();
    let with_overlays = RenderSettings {
        width: 256,
        height: 256,
        overlays: Overlays {
            line_of_action: true,
            motion_lines: Some(SpeedLineSettings::default()),
        },
        ..RenderSettings::default()
    };
    for clip in ["walk", "throw"] {
        let clip = rig.clip_id(clip).unwrap();
        let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &with_overlays).unwrap();
        for frame in [2, 9, r.frames() - 1] {
            let name = format!("svg-{}-{frame}", rig.clip(clip).name());
            let png = crate::support::straight_rgba(&r.frame_pixmap(frame).unwrap());
            let svg = svg_pixels(&frame_svg(&r, frame).unwrap());
            // Two rasterizers differ along anti-aliased edges only: a pixel or two here,
            // against about a thousand when the line of action is left out.
            let allowed = 64;
            if let Err(message) = crate::support::compare_images(&name, &png, &svg, 16, allowed) {
                panic!("{message}");
            }
        }
    }
}
