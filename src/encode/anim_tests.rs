use super::gif_writer::composite_rgb;
use super::*;
use tiny_skia::{Color, Paint, Pixmap, Rect, Transform};

/// A cartoon-like frame: paper background, a moving disc with an anti-aliased edge, a bar.
fn frame(i: u32, w: u32, h: u32) -> Pixmap {
    let mut p = Pixmap::new(w, h).unwrap();
    p.fill(Color::from_rgba8(0xf6, 0xf1, 0xe7, 255));
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    paint.set_color(Color::from_rgba8(0xd9, 0x48, 0x3b, 255));
    let path =
        tiny_skia::PathBuilder::from_circle(10.0 + 3.3 * i as f32, h as f32 / 2.0, h as f32 / 4.0).unwrap();
    p.fill_path(
        &path,
        &paint,
        tiny_skia::FillRule::Winding,
        Transform::identity(),
        None,
    );
    paint.set_color(Color::from_rgba8(0x2f, 0x4b, 0x8f, 255));
    p.fill_rect(
        Rect::from_xywh(0.0, h as f32 - 6.0, w as f32, 6.0).unwrap(),
        &paint,
        Transform::identity(),
        None,
    );
    p
}

fn rgb_of(p: &Pixmap) -> Vec<[u8; 3]> {
    p.pixels()
        .iter()
        .map(|c| [c.red(), c.green(), c.blue()])
        .collect()
}

fn max_err(a: &[[u8; 3]], b: &[[u8; 3]]) -> (u8, f64) {
    let mut worst = 0;
    let mut sum = 0u64;
    for (x, y) in a.iter().zip(b) {
        for ch in 0..3 {
            let d = x[ch].abs_diff(y[ch]);
            worst = worst.max(d);
            sum += u64::from(d);
        }
    }
    (worst, sum as f64 / (a.len() * 3) as f64)
}

#[test]
fn gif_round_trips_frames_delays_size_and_colours() {
    let (w, h) = (64, 40);
    let frames: Vec<Pixmap> = (0..10).map(|i| frame(i, w, h)).collect();
    let options = GifOptions {
        sample_frames: 4,
        ..GifOptions::default()
    };
    let mut gif_out = GifWriter::new(Vec::new(), w, h, 24.0, options).unwrap();
    for f in &frames {
        gif_out.push(f).unwrap();
    }
    assert_eq!(gif_out.frames(), 10);
    let bytes = gif_out.finish().unwrap();

    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(&bytes[..]).unwrap();
    assert_eq!((dec.width(), dec.height()), (w as u16, h as u16));
    assert_eq!(dec.repeat(), gif::Repeat::Infinite);
    let palette_len = dec.global_palette().unwrap().len() / 3;
    assert!(palette_len <= 256);
    let mut delays = Vec::new();
    let mut i = 0;
    while let Some(f) = dec.read_next_frame().unwrap() {
        assert!(f.palette.is_none(), "frame {i} has a local palette");
        delays.push(f.delay);
        let got: Vec<[u8; 3]> = f.buffer.chunks_exact(4).map(|c| [c[0], c[1], c[2]]).collect();
        let (worst, mean) = max_err(&got, &rgb_of(&frames[i]));
        assert!(worst <= 24 && mean < 1.0, "frame {i}: worst {worst}, mean {mean}");
        i += 1;
    }
    assert_eq!(i, 10);
    assert_eq!(delays, vec![4, 4, 5, 4, 4, 4, 4, 4, 5, 4]);
}

#[test]
fn the_flat_colours_survive_exactly_or_nearly() {
    let f = frame(0, 50, 30);
    let mut out = GifWriter::new(Vec::new(), 50, 30, 12.0, GifOptions::default()).unwrap();
    out.push(&f).unwrap();
    let bytes = out.finish().unwrap();
    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let mut dec = opts.read_info(&bytes[..]).unwrap();
    let got = dec.read_next_frame().unwrap().unwrap();
    // The corner is background, the bottom row is the bar.
    let px = |x: usize, y: usize| &got.buffer[(y * 50 + x) * 4..(y * 50 + x) * 4 + 3];
    for (c, want) in [(px(49, 0), [0xf6, 0xf1, 0xe7]), (px(25, 29), [0x2f, 0x4b, 0x8f])] {
        for ch in 0..3 {
            assert!(c[ch].abs_diff(want[ch]) <= 3, "{c:?} vs {want:?}");
        }
    }
    assert_eq!(got.delay, 8);
}

#[test]
fn a_caller_palette_is_used_as_given() {
    let palette = Palette::new(vec![[0, 0, 0], [255, 255, 255]]).unwrap();
    let mut out = GifWriter::with_palette(Vec::new(), 8, 8, 10.0, palette.clone()).unwrap();
    assert_eq!(out.palette(), Some(&palette));
    let mut p = Pixmap::new(8, 8).unwrap();
    p.fill(Color::from_rgba8(200, 200, 200, 255));
    out.push(&p).unwrap();
    let bytes = out.finish().unwrap();
    let mut dec = gif::DecodeOptions::new().read_info(&bytes[..]).unwrap();
    assert_eq!(&dec.global_palette().unwrap()[..6], &[0, 0, 0, 255, 255, 255]);
    let f = dec.read_next_frame().unwrap().unwrap();
    assert!(f.buffer.iter().all(|&i| i == 1));
}

#[test]
fn gif_rejects_bad_sizes_frames_and_rates() {
    assert!(matches!(
        GifWriter::new(Vec::new(), 0, 5, 24.0, GifOptions::default()),
        Err(EncodeError::BadSize { .. })
    ));
    assert!(matches!(
        GifWriter::new(Vec::new(), 70000, 5, 24.0, GifOptions::default()),
        Err(EncodeError::BadSize { .. })
    ));
    assert!(matches!(
        GifWriter::new(Vec::new(), 5, 5, 60.0, GifOptions::default()),
        Err(EncodeError::BadFps(_))
    ));
    let mut g = GifWriter::new(Vec::new(), 5, 5, 24.0, GifOptions::default()).unwrap();
    assert!(matches!(
        g.push(&Pixmap::new(6, 5).unwrap()),
        Err(EncodeError::WrongFrameSize { .. })
    ));
    assert!(matches!(g.finish(), Err(EncodeError::Empty(_))));
}

#[test]
fn transparent_pixels_show_the_matte() {
    let mut rgb = Vec::new();
    let mut p = Pixmap::new(2, 1).unwrap();
    p.pixels_mut()[1] = tiny_skia::PremultipliedColorU8::from_rgba(100, 0, 0, 128).unwrap();
    composite_rgb(&p, [10, 20, 30], &mut rgb);
    assert_eq!(&rgb[..3], &[10, 20, 30]);
    // 100 + 127/255 * (10, 20, 30).
    assert_eq!(&rgb[3..], &[105, 10, 15]);
}

/// The APNG of `frames` (all of one size) pushed one by one at `fps`.
fn pushed_apng(frames: &[Pixmap], fps: f32) -> Vec<u8> {
    let mut bytes = Vec::new();
    let (w, h) = (frames[0].width(), frames[0].height());
    let mut out = ApngWriter::new(&mut bytes, w, h, fps, frames.len() as u32).unwrap();
    for f in frames {
        out.push(f).unwrap();
    }
    out.finish().unwrap();
    bytes
}

#[test]
fn apng_round_trips_losslessly_with_its_delays() {
    let (w, h) = (48, 32);
    let frames: Vec<Pixmap> = (0..5).map(|i| frame(i, w, h)).collect();
    let bytes = pushed_apng(&frames, 24.0);

    let mut reader = png::Decoder::new(std::io::Cursor::new(&bytes))
        .read_info()
        .unwrap();
    let actl = reader.info().animation_control.unwrap();
    assert_eq!((actl.num_frames, actl.num_plays), (5, 0));
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    for (i, f) in frames.iter().enumerate() {
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (w, h));
        let fc = reader.info().frame_control.unwrap();
        assert_eq!((fc.delay_num, fc.delay_den), (1, 24), "frame {i}");
        let want: Vec<u8> = f
            .pixels()
            .iter()
            .flat_map(|p| {
                let c = p.demultiply();
                [c.red(), c.green(), c.blue(), c.alpha()]
            })
            .collect();
        assert!(buf[..want.len()] == want[..], "frame {i} differs");
    }
}

#[test]
fn apng_with_a_fractional_rate_counts_milliseconds() {
    let mut bytes = Vec::new();
    let mut out = ApngWriter::new(&mut bytes, 4, 4, 12.5, 3).unwrap();
    let f = frame(0, 4, 4);
    for _ in 0..3 {
        out.push(&f).unwrap();
    }
    out.finish().unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(&bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    for _ in 0..3 {
        reader.next_frame(&mut buf).unwrap();
        let fc = reader.info().frame_control.unwrap();
        assert_eq!((fc.delay_num, fc.delay_den), (80, 1000));
    }
}

#[test]
fn apng_counts_its_frames() {
    let f = frame(0, 4, 4);
    let mut out = ApngWriter::new(Vec::new(), 4, 4, 24.0, 2).unwrap();
    out.push(&f).unwrap();
    assert!(matches!(
        out.finish(),
        Err(EncodeError::FrameCount { declared: 2, got: 1 })
    ));
    let mut out = ApngWriter::new(Vec::new(), 4, 4, 24.0, 1).unwrap();
    out.push(&f).unwrap();
    assert!(matches!(out.push(&f), Err(EncodeError::FrameCount { .. })));
    assert!(ApngWriter::new(Vec::new(), 4, 4, 24.0, 0).is_err());
    assert!(ApngWriter::new(Vec::new(), 4, 4, -1.0, 3).is_err());
}

#[test]
fn frames_encoded_away_from_the_writer_give_the_bytes_of_pushed_frames() {
    let (w, h) = (40, 24);
    let options = GifOptions {
        sample_frames: 3,
        ..GifOptions::default()
    };
    let mut pushed = GifWriter::new(Vec::new(), w, h, 24.0, options).unwrap();
    let mut split = GifWriter::new(Vec::new(), w, h, 24.0, options).unwrap();
    let mut encoder = None;
    for i in 0..8 {
        let f = frame(i, w, h);
        pushed.push(&f).unwrap();
        match &mut encoder {
            None => {
                split.push(&f).unwrap();
                encoder = split.frame_encoder();
                assert_eq!(encoder.is_some(), i >= 2, "the palette is built after 3 frames");
            }
            Some(e) => split.push_encoded(e.encode(&f).unwrap()).unwrap(),
        }
    }
    assert_eq!(split.frames(), 8);
    assert_eq!(pushed.finish().unwrap(), split.finish().unwrap());
}

#[test]
fn an_encoded_frame_of_another_size_or_before_the_palette_is_refused() {
    let options = GifOptions {
        sample_frames: 1,
        ..GifOptions::default()
    };
    let mut small = GifWriter::new(Vec::new(), 8, 8, 24.0, options).unwrap();
    assert!(small.frame_encoder().is_none());
    small.push(&frame(0, 8, 8)).unwrap();
    let mut big = GifWriter::new(Vec::new(), 16, 8, 24.0, options).unwrap();
    big.push(&frame(0, 16, 8)).unwrap();
    let encoded = big.frame_encoder().unwrap().encode(&frame(1, 16, 8)).unwrap();
    assert!(matches!(
        small.push_encoded(encoded.clone()),
        Err(EncodeError::WrongFrameSize { .. })
    ));
    let mut waiting = GifWriter::new(Vec::new(), 16, 8, 24.0, GifOptions::default()).unwrap();
    assert!(waiting.push_encoded(encoded).is_err());
}

/// Frames encoded in chunks of `window` on two encoders (as two threads would) and accepted
/// in order after each chunk: some are encoded before the palette is shared and accepted
/// after it is built.
fn through_the_sink<S: FrameSink>(mut sink: S, frames: &[Pixmap], window: usize) -> Result<(), EncodeError> {
    let prototype = sink.encoder();
    let mut encoders = [prototype.clone(), prototype];
    for (c, chunk) in frames.chunks(window).enumerate() {
        let mut encoded = Vec::new();
        for (i, f) in chunk.iter().enumerate() {
            let t = c * window + i;
            encoded.push(encoders[t % 2].encode(t, f)?);
        }
        for (i, e) in encoded.into_iter().enumerate() {
            sink.accept(c * window + i, e)?;
        }
    }
    sink.finish()
}

/// The GIF of `frames` pushed one by one into `gif`.
fn pushed_gif(mut gif: GifWriter<Vec<u8>>, frames: &[Pixmap]) -> Vec<u8> {
    for f in frames {
        gif.push(f).unwrap();
    }
    gif.finish().unwrap()
}

#[test]
fn a_gif_driven_as_a_sink_is_the_gif_of_pushed_frames() {
    let (w, h) = (40, 24);
    let frames: Vec<Pixmap> = (0..11).map(|i| frame(i, w, h)).collect();
    let options = GifOptions {
        sample_frames: 4,
        ..GifOptions::default()
    };
    let pushed = pushed_gif(GifWriter::new(Vec::new(), w, h, 24.0, options).unwrap(), &frames);
    for window in [1, 3, 5, 16] {
        let mut bytes = Vec::new();
        through_the_sink(
            GifWriter::new(&mut bytes, w, h, 24.0, options).unwrap(),
            &frames,
            window,
        )
        .unwrap();
        assert!(bytes == pushed, "window {window}");
    }
    // With a palette from the start every frame is encoded away from the writer.
    let palette = Palette::new(vec![[0xf6, 0xf1, 0xe7], [0xd9, 0x48, 0x3b], [0x2f, 0x4b, 0x8f]]).unwrap();
    let pushed = pushed_gif(
        GifWriter::with_palette(Vec::new(), w, h, 24.0, palette.clone()).unwrap(),
        &frames,
    );
    let mut bytes = Vec::new();
    let sink = GifWriter::with_palette(&mut bytes, w, h, 24.0, palette).unwrap();
    through_the_sink(sink, &frames, 4).unwrap();
    assert!(bytes == pushed);
}

#[test]
fn an_apng_driven_as_a_sink_is_the_apng_of_pushed_frames() {
    let (w, h) = (30, 20);
    let frames: Vec<Pixmap> = (0..5).map(|i| frame(i, w, h)).collect();
    let pushed = pushed_apng(&frames, 12.5);
    let mut bytes = Vec::new();
    through_the_sink(ApngWriter::new(&mut bytes, w, h, 12.5, 5).unwrap(), &frames, 2).unwrap();
    assert!(bytes == pushed);
    // One frame short is refused at the end.
    let short = through_the_sink(ApngWriter::new(Vec::new(), w, h, 12.5, 6).unwrap(), &frames, 2);
    assert!(matches!(
        short,
        Err(EncodeError::FrameCount { declared: 6, got: 5 })
    ));
}

#[test]
fn a_sink_refuses_frames_of_another_size_from_its_encoders_and_from_others() {
    let (mut gif, other) = (
        GifWriter::new(Vec::new(), 8, 8, 24.0, GifOptions::default()).unwrap(),
        GifWriter::new(Vec::new(), 9, 8, 24.0, GifOptions::default()).unwrap(),
    );
    assert!(matches!(
        gif.encoder().encode(0, &frame(0, 9, 8)),
        Err(EncodeError::WrongFrameSize { .. })
    ));
    let foreign = other.encoder().encode(0, &frame(0, 9, 8)).unwrap();
    assert!(matches!(gif.accept(0, foreign), Err(EncodeError::ForeignFrame)));
    let (mut apng, other) = (
        ApngWriter::new(Vec::new(), 8, 8, 24.0, 1).unwrap(),
        ApngWriter::new(Vec::new(), 8, 9, 24.0, 1).unwrap(),
    );
    assert!(matches!(
        apng.encoder().encode(0, &frame(0, 8, 9)),
        Err(EncodeError::WrongFrameSize { .. })
    ));
    let foreign = other.encoder().encode(0, &frame(0, 8, 9)).unwrap();
    assert!(matches!(apng.accept(0, foreign), Err(EncodeError::ForeignFrame)));
}
