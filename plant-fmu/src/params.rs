//! The plant parameters the loaded meat sets (docs/meat-description.md "Parameters the meat sets", docs/design.md
//! §4.2): those a meat description also gives, `link_stiffness` and `link_damping` (`[links]`), `table_friction`
//! (`[table] friction`) and `modal_damping` (`[modes] damping_ratio`). Their start values are the shipped
//! meat's and stand for "the loaded meat's": a parameter left at its start value, or set to it (as tools that
//! write every start value back do), takes the value stored in the meat's modal file; one set to any other
//! value keeps it. So the interface is unchanged, and loading a meat gives its link properties unless the
//! user says otherwise.

use crate::cell::CellParams;
use meat::modal_file::StoredParams;

/// The parameters in force with a meat whose modal file stores `meat`: `set`, except that each parameter the
/// meat also gives takes the meat's value where `set` has its start value.
pub fn with_meat_defaults(set: &CellParams, meat: &StoredParams) -> CellParams {
    let start = CellParams::default();
    let pick = |value: f64, start: f64, meat: f64| if value == start { meat } else { value };
    CellParams {
        link_stiffness: pick(set.link_stiffness, start.link_stiffness, meat.link_stiffness),
        link_damping: pick(set.link_damping, start.link_damping, meat.link_damping),
        table_friction: pick(set.table_friction, start.table_friction, meat.friction),
        modal_damping: pick(set.modal_damping, start.modal_damping, meat.damping_ratio),
        ..set.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_meat_sets_what_is_left_at_its_start_value() {
        let meat = StoredParams {
            link_stiffness: 800.0,
            link_damping: 5.0,
            friction: 0.5,
            damping_ratio: 0.2,
            ..StoredParams::default()
        };
        let start = CellParams::default();
        let p = with_meat_defaults(&start, &meat);
        assert_eq!((p.link_stiffness, p.link_damping, p.table_friction, p.modal_damping), (800.0, 5.0, 0.5, 0.2));
        assert_eq!(
            CellParams { link_stiffness: 400.0, link_damping: 2.0, table_friction: 0.3, modal_damping: 0.1, ..p },
            start
        );
        // a value other than the start value is the user's; the rest is untouched
        let set = CellParams { link_stiffness: 600.0, knife_drag: 0.01, ..start.clone() };
        let p = with_meat_defaults(&set, &meat);
        assert_eq!((p.link_stiffness, p.link_damping, p.knife_drag), (600.0, 5.0, 0.01));
        // the shipped meat stores the start values: nothing changes
        assert_eq!(with_meat_defaults(&start, &StoredParams::default()), start);
    }
}
