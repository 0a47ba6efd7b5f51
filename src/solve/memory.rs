//! Reserving a solve's frames x bones fallibly: a rig whose limits were raised (or a caller's
//! own limits) may ask for more memory than the machine has, and that must come back as an
//! error naming the limits, not abort the process.

/// The memory a solve needs could not be reserved.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "cannot reserve {bytes} bytes for the solve ({cells} frames x bones): the clip is too long \
     for this machine's memory; lower its frames or the rig's limits (max_frames, max_bone_frames)"
)]
pub struct SolveMemoryError {
    /// The bytes asked for.
    pub bytes: u64,
    /// The cells (frames x bones, or the frames the smoothing's windows reach x bones).
    pub cells: u64,
}

/// `n` copies of `value`, the memory reserved fallibly.
pub(super) fn filled<T: Clone>(value: T, n: usize) -> Result<Vec<T>, SolveMemoryError> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| SolveMemoryError {
        bytes: (n as u64).saturating_mul(std::mem::size_of::<T>() as u64),
        cells: n as u64,
    })?;
    v.resize(n, value);
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_impossible_reservation_is_an_error() {
        let e = filled(0u64, usize::MAX / 4).unwrap_err();
        assert_eq!(e.cells, (usize::MAX / 4) as u64);
        assert!(e.to_string().contains("max_bone_frames"), "{e}");
        assert_eq!(filled(7u8, 3).unwrap(), vec![7, 7, 7]);
    }
}
