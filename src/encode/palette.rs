//! One palette of up to 256 colours for a whole animation, and a fast nearest-colour lookup.
//!
//! Cartoon frames hold a few flat colours and the anti-aliasing ramps between them, so a
//! palette built once from a sample of the frames serves every frame, and each frame costs only
//! a table lookup per pixel (no quantizer run per frame, which is what makes per-frame GIF
//! encoders slow). The palette comes from a histogram of 5-bit-per-channel bins that keep the
//! mean of their pixels (so a flat colour comes out exact), split by median cut where the
//! colour error is largest, then refined by a few rounds of weighted k-means.

/// Bits per channel of the histogram bins.
const HIST_BITS: u32 = 5;
/// Bits per channel of the lookup cache: a cached colour is at most 2 levels per channel away
/// from the pixel it stands for.
const CACHE_BITS: u32 = 6;
/// Rounds of k-means after median cut: enough to settle a few hundred entries on cartoon art.
const KMEANS_ROUNDS: usize = 4;
/// Marks a cache entry not yet computed.
const UNCACHED: u16 = u16::MAX;

/// A list of at most 256 RGB colours.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Palette {
    colors: Vec<[u8; 3]>,
}

impl Palette {
    /// A palette of these colours; `None` when there are none or more than 256.
    #[must_use]
    pub fn new(colors: Vec<[u8; 3]>) -> Option<Palette> {
        (!colors.is_empty() && colors.len() <= 256).then_some(Palette { colors })
    }

    /// The colours, in index order.
    #[must_use]
    pub fn colors(&self) -> &[[u8; 3]] {
        &self.colors
    }

    /// How many colours (1 to 256).
    #[must_use]
    pub fn len(&self) -> usize {
        self.colors.len()
    }

    /// Always false: a palette has at least one colour.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.colors.is_empty()
    }

    /// The colours as `r, g, b, r, g, b, ...`, the form of a GIF colour table.
    #[must_use]
    pub fn to_rgb_bytes(&self) -> Vec<u8> {
        self.colors.iter().flatten().copied().collect()
    }

    /// The index of the colour nearest to `rgb` (squared RGB distance), by a full search.
    #[must_use]
    pub fn nearest(&self, rgb: [u8; 3]) -> u8 {
        nearest_of(self.colors.iter().map(|c| c.map(f32::from)), rgb.map(f32::from)) as u8
    }
}

fn dist2(a: [f32; 3], b: [f32; 3]) -> f32 {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}

fn nearest_of(colors: impl IntoIterator<Item = [f32; 3]>, c: [f32; 3]) -> usize {
    let mut best = (0, f32::INFINITY);
    for (i, p) in colors.into_iter().enumerate() {
        let d = dist2(p, c);
        if d < best.1 {
            best = (i, d);
        }
    }
    best.0
}

#[derive(Clone, Copy, Default)]
struct Bin {
    count: u64,
    sum: [u64; 3],
}

/// Collects the colours of sample frames, then builds a [`Palette`].
///
/// Memory is fixed (one histogram of 32768 bins), whatever the number of pixels added.
#[derive(Clone)]
pub struct PaletteBuilder {
    bins: Vec<Bin>,
}

impl Default for PaletteBuilder {
    fn default() -> Self {
        PaletteBuilder::new()
    }
}

impl std::fmt::Debug for PaletteBuilder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let used = self.bins.iter().filter(|b| b.count > 0).count();
        f.debug_struct("PaletteBuilder")
            .field("bins_used", &used)
            .finish()
    }
}

impl PaletteBuilder {
    /// An empty histogram.
    #[must_use]
    pub fn new() -> PaletteBuilder {
        PaletteBuilder {
            bins: vec![Bin::default(); 1 << (3 * HIST_BITS)],
        }
    }

    /// Adds one colour.
    pub fn add(&mut self, rgb: [u8; 3]) {
        let shift = 8 - HIST_BITS;
        let i = ((rgb[0] as usize >> shift) << (2 * HIST_BITS))
            | ((rgb[1] as usize >> shift) << HIST_BITS)
            | (rgb[2] as usize >> shift);
        let bin = &mut self.bins[i];
        bin.count += 1;
        for (s, &c) in bin.sum.iter_mut().zip(&rgb) {
            *s += u64::from(c);
        }
    }

    /// Adds every pixel of an RGB buffer (`r, g, b, r, g, b, ...`).
    pub fn add_rgb(&mut self, rgb: &[u8]) {
        for p in rgb.chunks_exact(3) {
            self.add([p[0], p[1], p[2]]);
        }
    }

    /// How many pixels were added.
    #[must_use]
    pub fn pixels(&self) -> u64 {
        self.bins.iter().map(|b| b.count).sum()
    }

    /// A palette of at most `max_colors` (clamped to 1..=256) colours for what was added.
    /// With nothing added, the palette is black alone.
    #[must_use]
    pub fn build(&self, max_colors: usize) -> Palette {
        let max_colors = max_colors.clamp(1, 256);
        let points: Vec<Point> = self
            .bins
            .iter()
            .filter(|b| b.count > 0)
            .map(|b| {
                let n = b.count as f64;
                Point {
                    c: b.sum.map(|s| (s as f64 / n) as f32),
                    w: n,
                }
            })
            .collect();
        if points.is_empty() {
            return Palette {
                colors: vec![[0, 0, 0]],
            };
        }
        let mut centres = if points.len() <= max_colors {
            points.iter().map(|p| p.c).collect()
        } else {
            let mut centres = median_cut(&points, max_colors);
            kmeans(&points, &mut centres, KMEANS_ROUNDS);
            centres
        };
        let mut colors: Vec<[u8; 3]> = centres
            .drain(..)
            .map(|c| c.map(|v| v.round().clamp(0.0, 255.0) as u8))
            .collect();
        colors.sort_unstable();
        colors.dedup();
        Palette { colors }
    }
}

/// A histogram bin: the mean colour of its pixels and how many there were.
#[derive(Clone, Copy)]
struct Point {
    c: [f32; 3],
    w: f64,
}

/// A box of points with its weighted mean and squared error.
struct Cell {
    points: Vec<usize>,
    mean: [f32; 3],
    error: f64,
}

impl Cell {
    fn new(points: Vec<usize>, all: &[Point]) -> Cell {
        let mut sum = [0.0f64; 3];
        let mut w = 0.0;
        for &i in &points {
            for (s, &c) in sum.iter_mut().zip(&all[i].c) {
                *s += f64::from(c) * all[i].w;
            }
            w += all[i].w;
        }
        let mean = sum.map(|s| (s / w) as f32);
        let error = points
            .iter()
            .map(|&i| f64::from(dist2(all[i].c, mean)) * all[i].w)
            .sum();
        Cell { points, mean, error }
    }
}

/// Splits the point set into `n` boxes, each time the box of largest error at the weighted
/// median of its channel of largest spread; returns the boxes' means.
fn median_cut(all: &[Point], n: usize) -> Vec<[f32; 3]> {
    let mut cells = vec![Cell::new((0..all.len()).collect(), all)];
    while cells.len() < n {
        let Some((k, _)) = cells
            .iter()
            .enumerate()
            .filter(|(_, c)| c.points.len() > 1 && c.error > 0.0)
            .max_by(|a, b| a.1.error.total_cmp(&b.1.error))
        else {
            break;
        };
        let mut cell = cells.swap_remove(k);
        let spread = |ch: usize| {
            let (lo, hi) = cell.points.iter().fold((f32::MAX, f32::MIN), |(lo, hi), &i| {
                (lo.min(all[i].c[ch]), hi.max(all[i].c[ch]))
            });
            hi - lo
        };
        let ch = (0..3)
            .max_by(|&a, &b| spread(a).total_cmp(&spread(b)))
            .unwrap_or(0);
        cell.points
            .sort_by(|&a, &b| all[a].c[ch].total_cmp(&all[b].c[ch]));
        let half: f64 = cell.points.iter().map(|&i| all[i].w).sum::<f64>() / 2.0;
        let mut acc = 0.0;
        let mut cut = 1;
        for (j, &i) in cell.points.iter().enumerate() {
            acc += all[i].w;
            if acc >= half {
                cut = j + 1;
                break;
            }
        }
        // Both halves keep at least one point.
        let cut = cut.clamp(1, cell.points.len() - 1);
        let upper = cell.points.split_off(cut);
        cells.push(Cell::new(cell.points, all));
        cells.push(Cell::new(upper, all));
    }
    cells.into_iter().map(|c| c.mean).collect()
}

/// Lloyd's algorithm on weighted points; an entry that wins no point keeps its place.
fn kmeans(all: &[Point], centres: &mut [[f32; 3]], rounds: usize) {
    for _ in 0..rounds {
        let mut sums = vec![([0.0f64; 3], 0.0f64); centres.len()];
        for p in all {
            let k = nearest_of(centres.iter().copied(), p.c);
            for (s, &c) in sums[k].0.iter_mut().zip(&p.c) {
                *s += f64::from(c) * p.w;
            }
            sums[k].1 += p.w;
        }
        for (centre, (sum, w)) in centres.iter_mut().zip(&sums) {
            if *w > 0.0 {
                *centre = sum.map(|s| (s / w) as f32);
            }
        }
    }
}

/// Maps colours to palette indices through a lazily filled cache of 64 levels per channel,
/// so a frame costs one table read per pixel once its colours have been seen.
#[derive(Clone)]
pub struct PaletteMapper {
    palette: Palette,
    cache: Vec<u16>,
}

impl std::fmt::Debug for PaletteMapper {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PaletteMapper")
            .field("palette", &self.palette)
            .finish_non_exhaustive()
    }
}

impl PaletteMapper {
    /// A mapper onto `palette`.
    #[must_use]
    pub fn new(palette: Palette) -> PaletteMapper {
        PaletteMapper {
            palette,
            cache: vec![UNCACHED; 1 << (3 * CACHE_BITS)],
        }
    }

    /// The palette mapped onto.
    #[must_use]
    pub fn palette(&self) -> &Palette {
        &self.palette
    }

    /// The index of the palette colour nearest to the centre of `rgb`'s cache cell.
    pub fn index(&mut self, rgb: [u8; 3]) -> u8 {
        let shift = 8 - CACHE_BITS;
        let q = rgb.map(|c| (c >> shift) as usize);
        let key = (q[0] << (2 * CACHE_BITS)) | (q[1] << CACHE_BITS) | q[2];
        let cached = self.cache[key];
        if cached != UNCACHED {
            return cached as u8;
        }
        let half = (1u32 << shift) as f32 / 2.0;
        let centre = q.map(|v| ((v << shift) as f32 + half - 0.5).min(255.0));
        let found = nearest_of(self.palette.colors.iter().map(|c| c.map(f32::from)), centre) as u16;
        self.cache[key] = found;
        found as u8
    }

    /// Maps an RGB buffer (`r, g, b, ...`) to indices, replacing the contents of `out`.
    pub fn map_rgb(&mut self, rgb: &[u8], out: &mut Vec<u8>) {
        out.clear();
        out.reserve(rgb.len() / 3);
        for p in rgb.chunks_exact(3) {
            out.push(self.index([p[0], p[1], p[2]]));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_channel_error(a: [u8; 3], b: [u8; 3]) -> u8 {
        (0..3).map(|i| a[i].abs_diff(b[i])).max().unwrap()
    }

    /// A cartoon-like sample: five flat colours and 16-step ramps between neighbours.
    fn cartoon() -> (Vec<[u8; 3]>, Vec<u8>) {
        let flats: Vec<[u8; 3]> = vec![
            [0xf6, 0xf1, 0xe7],
            [0x1d, 0x1a, 0x1f],
            [0xd9, 0x48, 0x3b],
            [0x2f, 0x4b, 0x8f],
            [0xf4, 0xc9, 0xa0],
        ];
        let mut rgb = Vec::new();
        for (i, &f) in flats.iter().enumerate() {
            for _ in 0..5000 {
                rgb.extend_from_slice(&f);
            }
            for &g in &flats[i + 1..] {
                for t in 1..16u32 {
                    for ch in 0..3 {
                        let v = (f[ch] as u32 * (16 - t) + g[ch] as u32 * t) / 16;
                        rgb.push(v as u8);
                    }
                }
            }
        }
        (flats, rgb)
    }

    #[test]
    fn few_colours_come_out_exact() {
        let mut b = PaletteBuilder::new();
        let colours = [[255, 0, 0], [0, 128, 255], [7, 7, 7]];
        for c in colours {
            for _ in 0..10 {
                b.add(c);
            }
        }
        let p = b.build(256);
        assert_eq!(p.len(), 3);
        for c in colours {
            assert_eq!(p.colors()[p.nearest(c) as usize], c);
        }
    }

    #[test]
    fn a_cartoon_sample_keeps_its_flat_colours_and_ramps() {
        let (flats, rgb) = cartoon();
        let mut b = PaletteBuilder::new();
        b.add_rgb(&rgb);
        assert_eq!(b.pixels() as usize, rgb.len() / 3);
        let p = b.build(64);
        assert!(p.len() <= 64 && p.len() > 32, "{}", p.len());
        for f in &flats {
            let got = p.colors()[p.nearest(*f) as usize];
            assert!(max_channel_error(got, *f) <= 2, "{f:?} -> {got:?}");
        }
        let mut worst = 0;
        for c in rgb.chunks_exact(3) {
            let c = [c[0], c[1], c[2]];
            worst = worst.max(max_channel_error(p.colors()[p.nearest(c) as usize], c));
        }
        assert!(worst <= 40, "worst ramp error {worst}");
    }

    #[test]
    fn the_palette_never_exceeds_its_limit() {
        let mut b = PaletteBuilder::new();
        for r in (0..=255).step_by(5) {
            for g in (0..=255).step_by(5) {
                b.add([r as u8, g as u8, 100]);
            }
        }
        for n in [1, 2, 17, 256, 1000] {
            let p = b.build(n);
            assert!(p.len() <= n.clamp(1, 256) && !p.is_empty(), "{n}: {}", p.len());
        }
        assert_eq!(PaletteBuilder::new().build(16).colors(), &[[0, 0, 0]]);
    }

    #[test]
    fn the_mapper_agrees_with_the_full_search_within_a_cache_cell() {
        let (_, rgb) = cartoon();
        let mut b = PaletteBuilder::new();
        b.add_rgb(&rgb);
        let palette = b.build(48);
        let mut mapper = PaletteMapper::new(palette.clone());
        for c in rgb.chunks_exact(3).step_by(7) {
            let c = [c[0], c[1], c[2]];
            let fast = palette.colors()[mapper.index(c) as usize];
            let exact = palette.colors()[palette.nearest(c) as usize];
            let d = |p: [u8; 3]| dist2(p.map(f32::from), c.map(f32::from)).sqrt();
            // The cache answers for its cell's centre, at most sqrt(3) * 2 from the pixel.
            assert!(
                d(fast) <= d(exact) + 2.0 * 3f32.sqrt() * 2.0 + 1e-3,
                "{c:?}: {fast:?} vs {exact:?}"
            );
        }
        let mut out = Vec::new();
        mapper.map_rgb(&rgb[..30], &mut out);
        assert_eq!(out.len(), 10);
    }

    #[test]
    fn palette_bounds() {
        assert!(Palette::new(vec![]).is_none());
        assert!(Palette::new(vec![[0, 0, 0]; 257]).is_none());
        let p = Palette::new(vec![[1, 2, 3], [4, 5, 6]]).unwrap();
        assert_eq!(p.to_rgb_bytes(), vec![1, 2, 3, 4, 5, 6]);
    }
}
