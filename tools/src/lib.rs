//! kingpin-tools: the generator of the kingpin FMU's committed files and documentation
//! (binary `fmu-gen`). A workspace member of its own, so that the FMU binary (the `kingpin`
//! cdylib) carries none of its code or crates (quick-xml); the library only reads what it
//! writes: `src/fmi/table_gen.rs` (the variable table, index and GUID) and `src/fmi/vr.rs`.
//!
//! table.rs (builder, no VRs) → frozen.rs (VRs from modelDescription/value_references.txt) →
//! writers: fmi2_xml.rs (+ description.rs, version-neutral), header.rs, rust_source.rs,
//! doc_html.rs; codegen.rs ties them to their paths (`fmu-gen write | check`).

pub mod codegen;
pub mod description;
pub mod doc_html;
pub mod fmi2_xml;
pub mod fmi3_xml;
pub mod frozen;
pub mod header;
pub mod rust_source;
pub mod table;
