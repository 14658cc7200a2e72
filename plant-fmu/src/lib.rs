//! The plant FMU: its model arrives in its own issue; nothing is exported until it is real.
