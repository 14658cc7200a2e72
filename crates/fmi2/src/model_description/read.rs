//! Reading modelDescription.xml (arrives with the importer).
