//! The list of every block type: tag, documentation, ports, an example spec and the schema.
//!
//! typetag registers the spec types for deserialization through the linker; this list is the
//! explicit, ordered catalogue that `tribograph list`, the JSON schema and the tests read. A test
//! deserializes and builds the example of every entry, so a type missing from either side is
//! caught.

pub use crate::block::BlockType;

/// Every block type, in catalogue order.
pub fn block_types() -> &'static [BlockType] {
    &[
        crate::blocks::oil::TYPE,
        crate::blocks::oil_thermal::TYPE,
        crate::blocks::crankshaft::TYPE,
        crate::blocks::conrod::TYPE,
        crate::blocks::cylinder::TYPE,
        crate::blocks::journal_bearing::TYPE,
        crate::blocks::ring_pack::TYPE,
        crate::blocks::piston_skirt::TYPE,
        crate::blocks::pumps::oil_pump::TYPE,
        crate::blocks::pumps::coolant_pump::TYPE,
        crate::blocks::pumps::fuel_pump::TYPE,
        crate::blocks::pumps::common_rail_pump::TYPE,
        crate::blocks::accessory::TYPE,
        crate::blocks::empirical_engine::TYPE,
        crate::blocks::camshaft::TYPE,
        crate::blocks::valvetrain::TYPE,
        crate::blocks::bobweight::TYPE,
    ]
}

/// The block type with tag `tag`.
pub fn block_type(tag: &str) -> Option<&'static BlockType> {
    block_types().iter().find(|t| t.tag == tag)
}
