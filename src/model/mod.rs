//! The YAML model: spec types, units at the edge, library references, assemblies, overrides,
//! and the resolved model every later stage works from.
//!
//! [`load`](load::load) turns a file into a [`Model`]: every block named and typed, every
//! parameter deserialized into its spec, every connection explicit. [`Model::build`] then makes
//! the runtime blocks for one operating point.

pub mod builder;
pub mod error;
pub mod load;
pub mod node;
pub mod sections;

use std::collections::HashMap;
use std::sync::Arc;

use serde_yaml::{Mapping, Value};
use tribograph_components::block::{Block, BuildContext, BuildError, FrictionGroup, OperatingPoint};
use tribograph_components::physics::oil::Oil;

pub use error::{ModelError, ModelErrorKind};
pub use load::{load, LoadOptions, ModelEdit, ModelSource, DEFAULT_MODEL, EMBEDDED_LIBRARY};
use node::{FileDir, Node, SourceFile};
use sections::{EngineSpec, OperatingPointSpec, SimulationSpec};

/// `block.port`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PortRef {
    /// Block name.
    pub block: String,
    /// Port name (`main_load[3]`).
    pub port: String,
}

impl std::fmt::Display for PortRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.block, self.port)
    }
}

/// One explicit connection from an output to an input.
#[derive(Clone, Debug)]
pub struct Connection {
    /// The output.
    pub from: PortRef,
    /// The input.
    pub to: PortRef,
    /// Where the line that made it was written.
    pub origin: node::Origin,
    /// The line as written (before sugar expansion).
    pub text: String,
}

/// One block of the resolved model.
#[derive(Debug)]
pub struct ModelBlock {
    /// Full name (`main3`, `cyl2/rings`).
    pub name: String,
    /// Its type tag.
    pub tag: String,
    /// Friction group set in the model (else the block type's default).
    pub group: Option<FrictionGroup>,
    /// The typed spec.
    pub spec: Box<dyn tribograph_components::block::BlockSpec>,
    /// The spec's tree, for locating parameters in messages.
    pub node: Node,
    /// Directory its data paths resolve against.
    pub dir: FileDir,
}

type DataReader = dyn Fn(&str, Option<&FileDir>) -> Result<String, String> + Send + Sync;

/// A loaded, expanded and typed model.
pub struct Model {
    /// The model's name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// Where its data come from.
    pub source: Option<String>,
    /// Engine facts.
    pub engine: EngineSpec,
    /// Operating point of the file (runs may replace it).
    pub operating_point: OperatingPointSpec,
    /// Numerical knobs.
    pub simulation: SimulationSpec,
    /// Where `simulation.step` is written (else the `simulation` section), for the limit on the
    /// memory the step asks for ([`crate::sim::run_memory`]).
    pub step_origin: node::Origin,
    /// Every block.
    pub blocks: Vec<ModelBlock>,
    /// Every connection, explicit.
    pub connections: Vec<Connection>,
    /// The file's `strip:` section (a strip-test sequence), read by the strip study.
    pub strip: Option<Node>,
    /// The file it was loaded from.
    pub root_file: Arc<SourceFile>,
    data_reader: Arc<DataReader>,
}

impl std::fmt::Debug for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Model").field("name", &self.name).field("blocks", &self.blocks.len()).finish()
    }
}

/// Runtime blocks of a model for one operating point.
pub struct BuiltBlocks {
    /// In model order.
    pub blocks: Vec<Box<dyn Block>>,
}

impl Model {
    /// The block named `name`.
    pub fn block(&self, name: &str) -> Option<&ModelBlock> {
        self.blocks.iter().find(|b| b.name == name)
    }

    /// Turn a block's build error into a located model error.
    pub fn build_error(&self, block: &ModelBlock, e: BuildError) -> ModelError {
        let mut err = ModelError::new(ModelErrorKind::Build, e.message).block(&block.name);
        let mut origin = &block.node.origin;
        if let Some(p) = &e.param {
            // `rings.0.tension` style paths locate nested values.
            let mut node = &block.node;
            for seg in p.split('.') {
                let next = match &node.kind {
                    node::NodeKind::Map(_) => node.get(seg),
                    node::NodeKind::Seq(items) => seg.parse::<usize>().ok().and_then(|i| items.get(i)),
                    _ => None,
                };
                match next {
                    Some(n) => node = n,
                    None => break,
                }
            }
            origin = &node.origin;
            err = err.param(p);
        }
        if let Some(v) = e.valid {
            err = err.help(format!("valid: {v}"));
        }
        err.at(origin)
    }

    /// Build every runtime block for `op`. Oils are built first so film blocks can use them.
    pub fn build(&self, op: OperatingPoint) -> Result<BuiltBlocks, ModelError> {
        let mut oils: HashMap<String, Arc<Oil>> = HashMap::new();
        for b in &self.blocks {
            if let Some(oil) = b.spec.oil() {
                let oil = oil.map_err(|e| self.build_error(b, e))?;
                oils.insert(b.name.clone(), Arc::new(oil));
            }
        }
        let oil_lookup = |name: &str| oils.get(name).cloned();
        let mut blocks = Vec::with_capacity(self.blocks.len());
        for b in &self.blocks {
            let dir = b.dir.clone();
            let reader = self.data_reader.clone();
            let read_data = move |path: &str| reader(path, Some(&dir));
            let ctx = BuildContext {
                block_name: &b.name,
                operating_point: op,
                strokes: self.engine.strokes,
                oils: &oil_lookup,
                read_data: &read_data,
            };
            let built = b.spec.build(&ctx).map_err(|e| self.build_error(b, e))?;
            blocks.push(built);
        }
        Ok(BuiltBlocks { blocks })
    }

    /// The fully expanded model (every block with every parameter, defaults included, and
    /// every connection), as YAML. Units are SI, written out.
    pub fn resolved_yaml(&self) -> String {
        let mut root = Mapping::new();
        let s = |v: &str| Value::String(v.to_string());
        root.insert(s("model"), s(&self.name));
        if let Some(d) = &self.description {
            root.insert(s("description"), s(d));
        }
        if let Some(d) = &self.source {
            root.insert(s("source"), s(d));
        }
        root.insert(s("engine"), serde_yaml::to_value(&self.engine).expect("engine serializes"));
        root.insert(s("operating_point"), serde_yaml::to_value(&self.operating_point).expect("serializes"));
        root.insert(s("simulation"), serde_yaml::to_value(&self.simulation).expect("serializes"));
        let mut blocks = Mapping::new();
        for b in &self.blocks {
            let mut v = serde_yaml::to_value(&b.spec).expect("block spec serializes");
            if let (Value::Mapping(m), Some(g)) = (&mut v, b.group) {
                m.insert(s("group"), s(g.name()));
            }
            blocks.insert(s(&b.name), v);
        }
        root.insert(s("blocks"), Value::Mapping(blocks));
        let conns: Vec<Value> = self.connections.iter().map(|c| s(&format!("{} -> {}", c.from, c.to))).collect();
        root.insert(s("connections"), Value::Sequence(conns));
        serde_yaml::to_string(&Value::Mapping(root)).expect("resolved model serializes")
    }
}
