//! The list of every block type: tag, documentation, ports, an example spec and the schema.
//!
//! typetag registers the spec types for deserialization through the linker; this list is the
//! explicit, ordered catalogue that `tribograph list`, the JSON schema and the tests read. A test
//! deserializes and builds the example of every entry, so a type missing from either side is
//! caught.

pub use crate::block::BlockType;

/// Every block type, in catalogue order (the catalogue of [`crate::blocks`]).
pub fn block_types() -> &'static [BlockType] {
    crate::blocks::CATALOGUE
}

/// The block type with tag `tag`.
pub fn block_type(tag: &str) -> Option<&'static BlockType> {
    block_types().iter().find(|t| t.tag == tag)
}
