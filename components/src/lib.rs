//! The tribograph block API, the physics, and every component block.
//!
//! - [`units`]: dimensions and unit parsing at the YAML edge;
//! - [`block`]: the block contract (ports, sections, states, the runtime [`block::Block`] trait
//!   and the YAML [`block::BlockSpec`] trait);
//! - [`physics`]: the `tribograph-physics` crate (pure functions and solvers with no knowledge of
//!   blocks or graphs), re-exported;
//! - [`blocks`]: the component blocks, each a spec type (YAML) and a runtime type;
//! - [`registry`]: the catalogue of block types.
//!
//! Dependencies go one way: `physics` is its own crate and depends on nothing of ours (the
//! compiler enforces it), `blocks` on `physics` and `block`.

pub mod block;
/// The physics crate, re-exported so blocks and users reach it as `tribograph_components::physics`.
pub use tribograph_physics as physics;
pub mod blocks;
pub mod registry;
#[cfg(test)]
mod test_support;
pub mod units;

/// Call from a binary or test so the linker keeps every typetag registration of this crate.
pub fn link() {
    std::hint::black_box(registry::block_types().len());
}
