//! "Did you mean …?" for variable names: the nearest candidate by edit distance.

/// Levenshtein distance between two strings, counted in characters.
fn distance(a: &[char], b: &[char]) -> usize {
    // One row of the dynamic-programming table at a time.
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(diagonal + 1);
        }
    }
    row[b.len()]
}

/// The candidate nearest to `name`, if one is near enough to be a plausible typo: at most a third of the
/// name's length in edits (and at least one edit allowed). A candidate differing only in letter case wins.
/// Ties go to the first candidate.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let target: Vec<char> = name.chars().collect();
    let lower = name.to_lowercase();
    let limit = (target.len() / 3).max(1);
    let mut best: Option<(usize, &str)> = None;
    for candidate in candidates {
        if candidate == name {
            continue;
        }
        let d = if candidate.to_lowercase() == lower {
            0
        } else {
            let c: Vec<char> = candidate.chars().collect();
            distance(&target, &c)
        };
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, candidate));
        }
    }
    best.map(|(_, c)| c.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        let d = |a: &str, b: &str| distance(&a.chars().collect::<Vec<_>>(), &b.chars().collect::<Vec<_>>());
        assert_eq!(d("", ""), 0);
        assert_eq!(d("abc", ""), 3);
        assert_eq!(d("kitten", "sitting"), 3);
        assert_eq!(d("cutter.tau[8]", "cutter.tau[7]"), 1);
        assert_eq!(d("N·m", "N.m"), 1);
    }

    #[test]
    fn suggestions() {
        let names = ["cutter.tau[7]", "puller.tau[7]", "knife.x", "opening"];
        assert_eq!(suggest("cutter.tau[8]", names).as_deref(), Some("cutter.tau[7]"));
        assert_eq!(
            suggest("cutter.tau[8]", ["cutter.tau[1]", "cutter.tau[7]"]).as_deref(),
            Some("cutter.tau[1]"),
            "ties: the first"
        );
        assert_eq!(suggest("Opening", names).as_deref(), Some("opening"));
        assert_eq!(suggest("knife.y", names).as_deref(), Some("knife.x"));
        assert_eq!(suggest("oppening", names).as_deref(), Some("opening"));
        assert_eq!(suggest("something else entirely", names), None);
        assert_eq!(suggest("x", ["y"]).as_deref(), Some("y"));
        assert_eq!(suggest("x", std::iter::empty()), None);
    }
}
