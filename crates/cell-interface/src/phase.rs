//! The phases of a passage (docs/design.md §3), as the controller runs them and reports them in its
//! `phase` output.

use serde::{Deserialize, Serialize};

/// A phase of the passage sequence; its number is the value of the controller's `phase` output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// No usable guide line at the start of a passage: retract to the safe height and wait.
    Hold = 0,
    /// Move above the start extremity, turning the knife to the curve's heading there.
    Approach = 1,
    /// Descend to the passage's depth.
    Descend = 2,
    /// Cut along the guide line to the far extremity.
    Cut = 3,
    /// Rise above the meat.
    Rise = 4,
    /// Return to home.
    Return = 5,
    /// All passages done: hold home.
    Done = 6,
}

impl Phase {
    /// Every phase, in the order of their numbers.
    pub const ALL: [Phase; 7] =
        [Phase::Hold, Phase::Approach, Phase::Descend, Phase::Cut, Phase::Rise, Phase::Return, Phase::Done];

    /// The number the `phase` output carries.
    pub const fn number(self) -> i32 {
        self as i32
    }

    /// The phase of a number, if it is one.
    pub fn from_number(n: i32) -> Option<Phase> {
        Phase::ALL.get(usize::try_from(n).ok()?).copied()
    }

    /// A few words for logs and the model description.
    pub const fn label(self) -> &'static str {
        match self {
            Phase::Hold => "hold/retract",
            Phase::Approach => "approach",
            Phase::Descend => "descend",
            Phase::Cut => "cut",
            Phase::Rise => "rise",
            Phase::Return => "return",
            Phase::Done => "done",
        }
    }

    /// The list "0 hold/retract, 1 approach, …" the `phase` output's description gives.
    pub fn legend() -> String {
        Phase::ALL.iter().map(|p| format!("{} {}", p.number(), p.label())).collect::<Vec<_>>().join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_nothing_else_is_a_phase() {
        for (i, p) in Phase::ALL.iter().enumerate() {
            assert_eq!(p.number(), i as i32);
            assert_eq!(Phase::from_number(p.number()), Some(*p));
        }
        assert_eq!(Phase::from_number(-1), None);
        assert_eq!(Phase::from_number(7), None);
        assert_eq!(Phase::legend(), "0 hold/retract, 1 approach, 2 descend, 3 cut, 4 rise, 5 return, 6 done");
    }
}
