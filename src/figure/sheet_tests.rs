use super::*;

/// A dummy cell: a flat colour from the frame and the row, a dark bar, and the frame number.
fn dummy(frame: usize, row: usize, w: u32, h: u32) -> Pixmap {
    let mut p = Pixmap::new(w, h).unwrap();
    p.fill(colour_of(frame, row == 0));
    fill(
        &mut p,
        0.0,
        h as f32 - 6.0,
        w as f32,
        6.0,
        Color::from_rgba8(40, 40, 40, 255),
    );
    let font = Font::ubuntu_light();
    let style = TextStyle::new(w as f32 / 3.0, Color::WHITE).aligned(Align::Center);
    font.draw(&mut p, &frame.to_string(), w as f32 / 2.0, h as f32 / 2.0, &style);
    p
}

fn colour_of(frame: usize, straight: bool) -> Color {
    Color::from_rgba8(
        (40 + 17 * frame % 200) as u8,
        if straight { 200 } else { 90 },
        150,
        255,
    )
}

fn rgb(p: &Pixmap, x: u32, y: u32) -> [u8; 3] {
    let c = p.pixel(x, y).unwrap();
    [c.red(), c.green(), c.blue()]
}

fn as_rgb(c: Color) -> [u8; 3] {
    let c = c.to_color_u8();
    [c.red(), c.green(), c.blue()]
}

/// Pixels in a box much darker than the background.
fn dark_pixels(p: &Pixmap, x0: u32, y0: u32, x1: u32, y1: u32) -> usize {
    let mut n = 0;
    for y in y0..y1.min(p.height()) {
        for x in x0..x1.min(p.width()) {
            if rgb(p, x, y)[0] < 160 {
                n += 1;
            }
        }
    }
    n
}

/// Dark pixels in the label column beside `row`'s cells.
fn label_ink(sheet: &Pixmap, layout: &SheetLayout, style: &SheetStyle, row: u32) -> usize {
    let (_, top) = layout.cell_origin(row, 0);
    dark_pixels(
        sheet,
        style.margin,
        top,
        layout.label_right + 2,
        top + layout.cell_h,
    )
}

fn save(name: &str, p: &Pixmap) {
    // Set TOONBEND_FIGURE_DIR to keep the pictures for a look.
    if let Some(dir) = std::env::var_os("TOONBEND_FIGURE_DIR") {
        let path = std::path::Path::new(&dir).join(name);
        std::fs::write(
            &path,
            crate::encode::encode_png(p, crate::encode::PngCompression::Fast).unwrap(),
        )
        .unwrap();
    }
}

const FRAMES: [usize; 10] = [0, 3, 6, 9, 12, 15, 18, 21, 24, 27];

#[test]
fn the_sheet_is_the_size_of_its_layout_and_asks_for_the_layout_cells() {
    let style = SheetStyle::default();
    let layout = SheetLayout::new(FRAMES.len(), &style).unwrap();
    let mut asked = Vec::new();
    let sheet = compose_sheet(&FRAMES, &style, |f, s, w, h| {
        asked.push((f, s, w, h));
        dummy(f, s, w, h)
    })
    .unwrap();
    save("sheet_dummy.png", &sheet);
    assert_eq!((sheet.width(), sheet.height()), (1600, layout.height));
    assert_eq!(asked.len(), 20);
    // Straight row first, then bent, each left to right.
    for (i, &(f, s, w, h)) in asked.iter().enumerate() {
        assert_eq!((f, s), (FRAMES[i % 10], usize::from(i >= 10)));
        assert_eq!((w, h), (layout.cell_w, layout.cell_h));
    }
    // Ten cells and their gaps fill the grid inside the margins and the label column.
    assert!(layout.cell_w > 120, "{}", layout.cell_w);
    assert!(layout.grid_left > layout.label_right);
    let right = layout.cell_origin(0, 9).0 + layout.cell_w;
    assert!(
        right + style.margin <= 1600 && right + style.margin + 10 > 1600,
        "right edge {right}"
    );
}

#[test]
fn each_cell_lands_where_the_layout_says() {
    let style = SheetStyle::default();
    let layout = SheetLayout::new(FRAMES.len(), &style).unwrap();
    let sheet = compose_sheet(&FRAMES, &style, dummy).unwrap();
    for row in 0..2 {
        for (col, &f) in FRAMES.iter().enumerate() {
            let want = as_rgb(colour_of(f, row == 0));
            let (x, y) = layout.cell_origin(row, col as u32);
            let (x1, y1) = (x + layout.cell_w - 1, y + layout.cell_h - 1);
            // The corners of the cell are the cell's (the bar at the bottom is dark).
            assert_eq!(rgb(&sheet, x, y), want, "row {row} col {col} top-left");
            assert_eq!(rgb(&sheet, x1, y), want, "row {row} col {col} top-right");
            assert_eq!(
                rgb(&sheet, x, y1),
                [40, 40, 40],
                "row {row} col {col} bottom-left"
            );
            // Just outside is not.
            assert_ne!(rgb(&sheet, x - 1, y), want);
            assert_ne!(rgb(&sheet, x1 + 1, y), want);
            assert_ne!(rgb(&sheet, x, y - 1), want);
            assert_ne!(rgb(&sheet, x, y1 + 1), [40, 40, 40]);
        }
    }
}

#[test]
fn labels_and_frame_numbers_draw_ink_in_their_places() {
    let style = SheetStyle::default();
    let layout = SheetLayout::new(FRAMES.len(), &style).unwrap();
    let sheet = compose_sheet(&FRAMES, &style, dummy).unwrap();
    for row in 0..2 {
        let (_, top) = layout.cell_origin(row, 0);
        // The row label, in the label column beside the cell.
        let n = label_ink(&sheet, &layout, &style, row);
        assert!(n > 100, "row {row} label: {n} dark pixels");
        // Each frame number, in the band under its cell.
        for col in 0..10 {
            let (x, _) = layout.cell_origin(row, col);
            let band = top + layout.cell_h;
            let n = dark_pixels(&sheet, x, band, x + layout.cell_w, band + layout.number_h);
            assert!(n > 10, "row {row} col {col} number: {n}");
        }
    }
    // The straight label is wider than the bent one.
    let (_, t0) = layout.cell_origin(0, 0);
    let (_, t1) = layout.cell_origin(1, 0);
    let left_ink = |top: u32| {
        (style.margin..layout.label_right)
            .find(|&x| (top..top + layout.cell_h).any(|y| rgb(&sheet, x, y)[0] < 160))
            .unwrap()
    };
    assert!(left_ink(t0) + 20 < left_ink(t1));
}

#[test]
fn the_background_and_a_separator_are_there() {
    let style = SheetStyle::default();
    let layout = SheetLayout::new(FRAMES.len(), &style).unwrap();
    let sheet = compose_sheet(&FRAMES, &style, dummy).unwrap();
    assert_eq!(rgb(&sheet, 1, 1), as_rgb(style.background));
    // A rule runs between the rows.
    let between = layout.grid_top + layout.cell_h + layout.number_h;
    let x = layout.cell_origin(0, 4).0 + 5;
    assert!((between..between + style.row_gap).any(|y| rgb(&sheet, x, y) == as_rgb(style.rule)));
    // And between two columns.
    let (x3, y) = layout.cell_origin(0, 3);
    assert!((x3 - style.gap..x3).any(|x| rgb(&sheet, x, y + 10) == as_rgb(style.rule)));
}

#[test]
fn a_title_pushes_the_grid_down() {
    let plain = SheetLayout::new(8, &SheetStyle::default()).unwrap();
    let style = SheetStyle {
        title: Some("walk: straight and bent".into()),
        ..SheetStyle::default()
    };
    let titled = SheetLayout::new(8, &style).unwrap();
    assert!(titled.grid_top > plain.grid_top + 30);
    assert_eq!(titled.height - plain.height, titled.grid_top - plain.grid_top);
    let sheet = compose_sheet(&[1, 2, 3, 4, 5, 6, 7, 8], &style, dummy).unwrap();
    assert!(dark_pixels(&sheet, 0, 0, 800, titled.grid_top) > 200);
}

#[test]
fn bad_sheets_are_errors_not_panics() {
    let style = SheetStyle::default();
    assert!(matches!(
        compose_sheet(&[], &style, dummy),
        Err(FigureError::Empty(_))
    ));
    let narrow = SheetStyle::for_width(300);
    let many: Vec<usize> = (0..40).collect();
    assert!(matches!(
        compose_sheet(&many, &narrow, dummy),
        Err(FigureError::BadSize { .. })
    ));
    let wrong = compose_sheet(&[1, 2], &style, |f, s, w, h| dummy(f, s, w + 1, h));
    assert!(matches!(wrong, Err(FigureError::WrongCellSize { .. })));
    let flat = SheetStyle {
        cell_aspect: 0.0,
        ..SheetStyle::default()
    };
    assert!(SheetLayout::new(3, &flat).is_err());
}

#[test]
fn a_smaller_sheet_scales_its_type() {
    let small = SheetStyle::for_width(800);
    assert!((small.label_px - 15.0).abs() < 1e-3);
    let layout = SheetLayout::new(8, &small).unwrap();
    let sheet = compose_sheet(&[0, 1, 2, 3, 4, 5, 6, 7], &small, dummy).unwrap();
    assert_eq!((sheet.width(), sheet.height()), (800, layout.height));
}

#[test]
fn the_sweep_places_and_labels_each_value() {
    let style = SheetStyle {
        title: Some("frame 12 at three bends".into()),
        ..SheetStyle::for_width(1200)
    };
    let values = [0.0, 20.0, 40.0, 62.5];
    let layout = SweepLayout::new(values.len(), &style).unwrap();
    let mut asked = Vec::new();
    let sweep = compose_sweep(&values, &style, |b, w, h| {
        asked.push(b);
        dummy(b as usize, 0, w, h)
    })
    .unwrap();
    save("sweep_dummy.png", &sweep);
    assert_eq!(asked, values);
    assert_eq!((sweep.width(), sweep.height()), (1200, layout.height));
    for (col, &b) in values.iter().enumerate() {
        let (x, y) = layout.cell_origin(col as u32);
        assert_eq!(rgb(&sweep, x, y), as_rgb(colour_of(b as usize, true)));
        assert_ne!(rgb(&sweep, x - 1, y), as_rgb(colour_of(b as usize, true)));
        let band = y + layout.cell_h;
        let n = dark_pixels(&sweep, x, band, x + layout.cell_w, band + layout.label_h);
        assert!(n > 50, "label of {b}: {n}");
    }
    assert_eq!(sweep_label(0.0), "b_max = 0\u{b0} (straight)");
    assert_eq!(sweep_label(62.5), "b_max = 62.5\u{b0}");
    assert!(matches!(
        compose_sweep(&[f32::NAN], &style, |b, w, h| dummy(b as usize, 0, w, h)),
        Err(FigureError::BadAngle(_))
    ));
    assert!(matches!(
        compose_sweep(&[], &style, |b, w, h| dummy(b as usize, 0, w, h)),
        Err(FigureError::Empty(_))
    ));
}

#[test]
fn rows_wrap_into_bands_of_the_rows_one_under_another() {
    let style = SheetStyle {
        rows: vec!["straight".into(), "paper".into(), "steady".into()],
        per_band: 4,
        ..SheetStyle::default()
    };
    let frames = [0, 3, 6, 9, 12, 15, 18];
    let layout = SheetLayout::new(frames.len(), &style).unwrap();
    assert_eq!((layout.columns, layout.rows, layout.bands), (4, 3, 2));
    let mut asked = Vec::new();
    let sheet = compose_sheet(&frames, &style, |f, r, w, h| {
        asked.push((f, r));
        dummy(f, r, w, h)
    })
    .unwrap();
    save("sheet_bands.png", &sheet);
    assert_eq!(asked.len(), 21);
    assert_eq!((sheet.width(), sheet.height()), (1600, layout.height));
    // Frame 12, the fifth, opens the second band: its straight cell under the first band's
    // last row, a band gap lower.
    let (row, col) = layout.place_of(4, 0);
    assert_eq!((row, col), (3, 0));
    let (x, y) = layout.cell_origin(row, col);
    assert_eq!(rgb(&sheet, x + 2, y + 2), as_rgb(colour_of(12, true)));
    let (_, last) = layout.cell_origin(2, 0);
    assert!(y > last + layout.cell_h + layout.number_h + style.row_gap);
    // The second band has three cells; the fourth place is empty.
    let (x4, y4) = layout.cell_origin(3, 3);
    assert_eq!(rgb(&sheet, x4 + 2, y4 + 2), as_rgb(style.background));
    // Each row of each band is labelled.
    for row in 0..6 {
        let n = label_ink(&sheet, &layout, &style, row);
        assert!(n > 100, "row {row} label: {n} dark pixels");
    }
}
