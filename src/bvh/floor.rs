//! The floor a capture walks on: where its planted feet touch down, and how much that floor
//! slopes in the drawing (a capture whose up axis is not square to its floor makes a walk
//! climb or sink as it travels).

use glam::Vec2;

/// Floor slopes below this (radians) are left alone: too small to see.
pub(crate) const MIN_TILT: f32 = 0.1 * std::f32::consts::PI / 180.0;
/// Slopes above this are a real slope (a ramp), not a tilted capture.
pub(crate) const MAX_TILT: f32 = 5.0 * std::f32::consts::PI / 180.0;

/// Planted-foot frames needed to tell the floor.
pub(crate) const MIN_CONTACTS: usize = 4;

/// Where the capture touches its floor: the lowest joint of every frame on which that joint
/// stands still (moving under a quarter of the figure's height per second: a planted foot).
pub(crate) fn floor_contacts(joints2: &[Vec<Vec2>], height: f32, fps: f32) -> Vec<Vec2> {
    let lowest = |frame: &[Vec2]| (0..frame.len()).min_by(|&a, &b| frame[a].y.total_cmp(&frame[b].y));
    let still = 0.25 * height / fps;
    (1..joints2.len().saturating_sub(1))
        .filter_map(|i| {
            let j = lowest(&joints2[i])?;
            let moved = joints2[i + 1][j].distance(joints2[i - 1][j]) * 0.5;
            (moved < still).then_some(joints2[i][j])
        })
        .collect()
}

/// The slope of the floor in the drawing (radians): a line fitted through the contacts, when
/// they spread along at least half the figure's height of travel and it slopes between
/// [`MIN_TILT`] and [`MAX_TILT`].
pub(crate) fn floor_tilt(contacts: &[Vec2], height: f32) -> Option<f32> {
    let (x0, x1) = contacts
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), p| {
            (a.min(p.x), b.max(p.x))
        });
    if contacts.len() < MIN_CONTACTS || x1 - x0 < 0.5 * height {
        return None;
    }
    let mean = contacts.iter().copied().sum::<Vec2>() / contacts.len() as f32;
    let (sxy, sxx) = contacts.iter().fold((0.0, 0.0), |(sxy, sxx), p| {
        let d = *p - mean;
        (sxy + d.x * d.y, sxx + d.x * d.x)
    });
    let angle = (sxy / sxx).atan();
    (angle.is_finite() && (MIN_TILT..=MAX_TILT).contains(&angle.abs())).then_some(angle)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A figure 20 tall walking along a floor of slope `angle`: a hip joint and two feet that
    /// take turns standing still on the floor for 6 frames and swinging through the air
    /// for 6, at 24 fps.
    fn walk(angle: f32) -> Vec<Vec<Vec2>> {
        let slope = angle.tan();
        let floor = |x: f32| 3.0 + slope * x;
        let stride = 10.0;
        (0..96)
            .map(|i| {
                let step = (i / 6) as f32;
                let phase = (i % 6) as f32 / 6.0;
                let hip_x = 20.0 * i as f32 / 24.0;
                let foot = |lead: bool| {
                    // Planted on even steps for one foot, odd for the other.
                    let planted = ((i / 6) % 2 == 0) == lead;
                    let x = if planted {
                        step * 0.5 * stride
                    } else {
                        (step + phase) * 0.5 * stride
                    };
                    let lift = if planted {
                        0.0
                    } else {
                        2.0 * (phase * std::f32::consts::PI).sin()
                    };
                    Vec2::new(x, floor(x) + lift)
                };
                vec![Vec2::new(hip_x, floor(hip_x) + 10.0), foot(true), foot(false)]
            })
            .collect()
    }

    #[test]
    fn a_sloping_floor_is_found_under_the_planted_feet() {
        for deg in [-2.0f32, 1.0, 3.0] {
            let joints = walk(deg.to_radians());
            let contacts = floor_contacts(&joints, 20.0, 24.0);
            assert!(contacts.len() > 30, "{deg}: {} contacts", contacts.len());
            let tilt = floor_tilt(&contacts, 20.0).expect("a slope");
            assert!(
                (tilt.to_degrees() - deg).abs() < 0.05,
                "{deg} degrees found as {}",
                tilt.to_degrees()
            );
        }
    }

    #[test]
    fn a_level_floor_a_ramp_and_a_figure_standing_still_are_left_alone() {
        assert_eq!(floor_tilt(&floor_contacts(&walk(0.0), 20.0, 24.0), 20.0), None);
        // Steeper than a tilted capture: a real slope.
        assert_eq!(
            floor_tilt(&floor_contacts(&walk(8f32.to_radians()), 20.0, 24.0), 20.0),
            None
        );
        // Contacts in one place tell no slope.
        let still: Vec<Vec<Vec2>> = (0..24).map(|_| vec![Vec2::new(0.0, 10.0), Vec2::ZERO]).collect();
        assert_eq!(floor_tilt(&floor_contacts(&still, 20.0, 24.0), 20.0), None);
    }
}
