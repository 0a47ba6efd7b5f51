//! The closest of a list of names to a name that is not in it: the "did you mean" of an
//! error message, for the loader's unknown bones and fields and the command line's clips.

/// Names longer than this are not compared for a "did you mean" hint (the comparison is
/// quadratic in the length).
const NEAREST_MAX_LEN: usize = 64;

/// The closest of `known` to `name` by edit distance, if it is close enough to be a typo.
#[must_use]
pub fn nearest<'a, I: IntoIterator<Item = &'a str>>(name: &str, known: I) -> Option<String> {
    if name.len() > NEAREST_MAX_LEN {
        return None;
    }
    let mut best: Option<(usize, &str)> = None;
    for k in known {
        if k.len() > NEAREST_MAX_LEN {
            continue;
        }
        let d = edit_distance(name, k);
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, k));
        }
    }
    best.filter(|(d, k)| *d <= (k.len().max(name.len()) / 3).max(1))
        .map(|(_, k)| k.to_string())
}

/// Edits (insert, delete, replace, or swap two neighbours) from `a` to `b`: a swapped pair
/// of letters, the commonest typo, counts as one.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    // Three rows of the optimal-string-alignment table: i-2, i-1, i.
    let mut two_up: Vec<usize> = vec![0; b.len() + 1];
    let mut up: Vec<usize> = (0..=b.len()).collect();
    let mut row: Vec<usize> = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        row[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (up[j] + 1).min(row[j - 1] + 1).min(up[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(two_up[j - 2] + 1);
            }
            row[j] = d;
        }
        std::mem::swap(&mut two_up, &mut up);
        std::mem::swap(&mut up, &mut row);
    }
    up[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_finds_a_typo_and_not_a_stranger() {
        assert_eq!(nearest("shinl", ["shin_l", "thigh_l"]), Some("shin_l".into()));
        assert_eq!(nearest("zzzzzz", ["shin_l", "thigh_l"]), None);
    }

    #[test]
    fn a_swapped_pair_is_one_edit() {
        assert_eq!(edit_distance("valeu", "value"), 1);
        assert_eq!(edit_distance("wlak", "walk"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("abc", ""), 3);
        assert_eq!(nearest("wlak", ["walk", "kick"]), Some("walk".into()));
    }

    #[test]
    fn nearest_skips_names_too_long_to_compare() {
        let long = "a".repeat(NEAREST_MAX_LEN + 1);
        assert_eq!(nearest(&long, [long.as_str()]), None);
        assert_eq!(nearest("ab", [long.as_str(), "abc"]), Some("abc".into()));
    }
}
