//! modelDescription.xml from variable declarations.
