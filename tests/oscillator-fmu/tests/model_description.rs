//! The checked-in modelDescription/oscillator.xml must be what the variable table generates.

#[test]
fn checked_in_model_description_is_up_to_date() {
    let desc = oscillator::model_description().expect("the variable table is valid");
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/oscillator.xml");
    if let Err(e) = fmi2::export::check_checked_in(&desc, &path) {
        panic!("{e}");
    }
}
