//! The component blocks. Each module holds a block's YAML spec type (serde + typetag +
//! schemars, validated in `build`) and its runtime type (implements [`crate::block::Block`]),
//! plus its [`crate::registry::BlockType`] entry `TYPE`.

pub mod accessory;
pub mod bobweight;
pub mod camshaft;
pub mod common;
pub mod conrod;
pub mod crankshaft;
pub mod cylinder;
pub mod driven;
pub mod empirical_engine;
pub mod journal_bearing;
pub mod oil;
pub mod oil_thermal;
pub mod piston_skirt;
pub mod pumps;
pub mod ring_pack;
pub mod valvetrain;
