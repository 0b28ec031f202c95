//! Master/slave cylinder phasing (001 ch 9.1): find blocks that are identical copies of another
//! block fed by delayed copies of its inputs, so that the simulator can give them the master's
//! trace, delayed, instead of solving them.
//!
//! Every output gets a *phase signature*: a hash of what it is (block type, resolved spec,
//! section, port, and the signatures of the inputs its section reads) plus its *timing*: constant
//! over the cycle, the family's reference signal delayed by a crank angle, or varying in no known
//! relation to anything else. The crankshaft declares its throw angles as one signal delayed by
//! each cylinder's firing offset, its angle as the crank angle and its prescribed speed as
//! invariant ([`OutputPhase`]); a camshaft declares its cam angle as the crank angle scaled by its
//! drive ratio. Blocks that depend on the cycle only through their inputs
//! ([`Block::phase_shiftable`]) pass the signature on: their inputs may be delayed by different
//! amounts (an exhaust valve train reads the cam angle and its cylinder's pressure), and the
//! signature holds each input's delay relative to the block's first delayed input, whose delay
//! is the block's. A block reading a varying signal is never a slave. Two such blocks with equal
//! signatures are the same computation at two delays: the later one is a slave of the first.
//!
//! A block may declare its own phase on an angle input ([`Block::own_phase`]: a valve train's
//! lobe phase on the cam angle, which it only uses as `cam_angle - lobe_phase`). If that input is
//! an angle turning with the crank at `rate` rad per crank rad, the block is its phase-free copy
//! (the phase parameter left out of the spec compared) fed the angle delayed by `shift / rate`
//! more: valve trains with different lobe phases on one camshaft are then master and slave, the
//! delay the difference of their phases in crank angle. A common input like the cam angle is not
//! a delayed copy by itself; it becomes one only through the declared phase, and only because it
//! is an angle that turns uniformly with the crank (a common speed must be constant).

use std::collections::HashMap;
use std::hash::{DefaultHasher, Hash, Hasher};

use petgraph::graph::NodeIndex;
use tribograph_components::block::{Block, Interface, OutputPhase, OwnPhase};

use super::ScheduledSection;

/// A block replaced by its master's delayed trace.
#[derive(Clone, Debug, PartialEq)]
pub struct Slave {
    /// Index of the master block.
    pub master: usize,
    /// Delay behind the master, in steps.
    pub delay_steps: usize,
    /// Delay behind the master, rad.
    pub delay: f64,
}

/// How a signal moves with the cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Timing {
    /// Constant over the cycle.
    Invariant,
    /// Its family's reference signal delayed by this crank angle (rad, in `[0, cycle)`).
    Delayed(f64),
    /// Varies in no known relation to other signals.
    Varying,
}

/// An angle turning uniformly with the crank: `rate` rad per rad of crank angle, modulo `period`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct AngleLink {
    rate: f64,
    period: f64,
}

#[derive(Clone, Copy, Debug)]
struct Phase {
    signature: u64,
    timing: Timing,
    /// Set for angles turning with the crank (timing `Delayed`).
    angle: Option<AngleLink>,
}

fn hash_of(parts: impl Hash) -> u64 {
    let mut h = DefaultHasher::new();
    parts.hash(&mut h);
    h.finish()
}

/// Resolution of the relative delays hashed into a signature, rad.
const DELAY_RESOLUTION: f64 = 1e-9;

/// A relative delay in `[0, cycle)` as a whole number of [`DELAY_RESOLUTION`]s, wrapped so that
/// delays a rounding below the cycle count as 0.
fn quantized_delay(delay: f64, cycle: f64) -> i64 {
    let n = (cycle / DELAY_RESOLUTION).round() as i64;
    ((delay.rem_euclid(cycle) / DELAY_RESOLUTION).round() as i64).rem_euclid(n.max(1))
}

/// `spec` (the type tag, a newline and the spec's YAML) without the top-level key `parameter`;
/// None if the YAML is not a mapping.
fn without_parameter(spec: &str, parameter: &str) -> Option<String> {
    let (tag, yaml) = spec.split_once('\n')?;
    match serde_yaml::from_str::<serde_yaml::Value>(yaml).ok()? {
        serde_yaml::Value::Mapping(mut m) => {
            m.remove(parameter);
            Some(format!("{tag}\n{}", serde_yaml::to_string(&m).ok()?))
        }
        _ => None,
    }
}

/// Where one input reads from, for the analysis.
pub(super) enum Feed {
    /// Outputs `(block, output)` (several for a summing input).
    Outputs(Vec<(usize, usize)>),
    /// An open optional input reading a constant.
    Constant(f64),
}

/// Find the slaves. `specs[b]` is block b's resolved spec text, `feeds[b][i]` what input i of
/// block b reads, `order` the sections in topological order, `step` the crank-angle step and
/// `cycle` the cycle angle (rad). Returns, per block, its master if it is a slave.
pub(super) fn find_slaves(
    blocks: &[Box<dyn Block>],
    ifaces: &[Interface],
    specs: &[String],
    feeds: &[Vec<Feed>],
    order: &[(NodeIndex, ScheduledSection)],
    step: f64,
    cycle: f64,
) -> Vec<Option<Slave>> {
    let n = blocks.len();
    let mut phases: Vec<Vec<Option<Phase>>> = ifaces.iter().map(|i| vec![None; i.outputs.len()]).collect();
    // Per block: the delay of its first delayed input (the block's delay), and whether its
    // inputs allow it to be a slave at all.
    let mut block_delay: Vec<Option<f64>> = vec![None; n];
    let mut consistent = vec![true; n];
    let declared: Vec<Vec<OutputPhase>> = blocks.iter().map(|b| b.output_phases()).collect();
    let shiftable: Vec<bool> = blocks.iter().map(|b| b.phase_shiftable()).collect();
    let own_phases: Vec<Option<OwnPhase>> =
        blocks.iter().zip(&shiftable).map(|(b, &s)| if s { b.own_phase() } else { None }).collect();
    // Per block with an own phase: decided at its first section, `Some((shift in crank angle,
    // spec without the phase))` if the phase input is an angle turning with the crank.
    let mut normalised: Vec<Option<Option<(f64, String)>>> = vec![None; n];
    let unique =
        |b: usize, o: usize| Phase { signature: hash_of(("unique", b, o)), timing: Timing::Varying, angle: None };
    let source_phase = |phases: &[Vec<Option<Phase>>], fb: usize, fo: usize| phases[fb][fo].unwrap_or(unique(fb, fo));
    // The single source of input i of block b, if it has exactly one.
    let single_source = |b: usize, i: usize| match &feeds[b][i] {
        Feed::Outputs(srcs) if srcs.len() == 1 => Some(srcs[0]),
        _ => None,
    };

    for (_, s) in order {
        let (b, si) = (s.block, s.section);
        let section = &ifaces[b].sections[si];
        // Explicit declarations first.
        if !declared[b].is_empty() {
            for &o in &section.outputs {
                phases[b][o] = Some(match declared[b][o] {
                    OutputPhase::Derived => unique(b, o),
                    OutputPhase::Invariant => {
                        Phase { signature: hash_of(("invariant", b, o)), timing: Timing::Invariant, angle: None }
                    }
                    OutputPhase::Delayed { family, delay } => Phase {
                        signature: hash_of(("family", b, family)),
                        timing: Timing::Delayed(delay.rem_euclid(cycle)),
                        angle: None,
                    },
                    OutputPhase::CrankAngle => Phase {
                        signature: hash_of(("crank angle", b, o)),
                        timing: Timing::Delayed(0.0),
                        angle: Some(AngleLink { rate: 1.0, period: cycle }),
                    },
                    OutputPhase::ScaledAngle { input, ratio, period } => {
                        let source = single_source(b, input).map(|(fb, fo)| source_phase(&phases, fb, fo));
                        match source {
                            Some(Phase { signature, timing: Timing::Delayed(d), angle: Some(link) })
                                if section.reads.contains(&input) && ratio != 0.0 && period > 0.0 =>
                            {
                                // ratio * (x mod P) = ratio x modulo |ratio| P: a whole number of
                                // output periods keeps the output linear in the crank angle.
                                let turns = (ratio * link.period / period).abs();
                                if turns >= 0.5 && (turns - turns.round()).abs() < 1e-9 * turns {
                                    Phase {
                                        signature: hash_of(("scaled angle", &specs[b], o, signature)),
                                        timing: Timing::Delayed(d),
                                        angle: Some(AngleLink { rate: ratio * link.rate, period }),
                                    }
                                } else {
                                    unique(b, o)
                                }
                            }
                            _ => unique(b, o),
                        }
                    }
                });
            }
            continue;
        }
        if !shiftable[b] {
            for &o in &section.outputs {
                phases[b][o] = Some(unique(b, o));
            }
            continue;
        }
        // A block with its own phase: normalise it at its first section.
        if let (Some(own), None) = (own_phases[b], &normalised[b]) {
            let link = single_source(b, own.input).and_then(|(fb, fo)| phases[fb][fo]).and_then(|p| match p {
                Phase { timing: Timing::Delayed(_), angle: Some(link), .. } => Some(link),
                _ => None,
            });
            normalised[b] = Some(match link {
                Some(link)
                    if link.rate != 0.0
                        && (link.period - own.period).abs() <= 1e-12 * own.period
                        && own.shift.is_finite() =>
                {
                    without_parameter(&specs[b], own.parameter).map(|spec| (own.shift / link.rate, spec))
                }
                _ => None,
            });
        }
        let (own_input, own_shift, spec) = match (&own_phases[b], &normalised[b]) {
            (Some(own), Some(Some((shift, spec)))) => (Some(own.input), *shift, spec),
            _ => (None, 0.0, &specs[b]),
        };
        // A shiftable block: combine the inputs this section reads.
        let mut input_sigs: Vec<u64> = Vec::with_capacity(section.reads.len());
        let mut ok = true;
        for &i in &section.reads {
            match &feeds[b][i] {
                Feed::Constant(v) => input_sigs.push(hash_of(("constant", i, v.to_bits()))),
                Feed::Outputs(srcs) => {
                    for &(fb, fo) in srcs {
                        let p = source_phase(&phases, fb, fo);
                        let timing = match p.timing {
                            // The block reads `angle - shift`: the angle `shift / rate` later.
                            Timing::Delayed(d) if own_input == Some(i) => {
                                Timing::Delayed((d + own_shift).rem_euclid(cycle))
                            }
                            t => t,
                        };
                        match timing {
                            Timing::Varying => ok = false,
                            Timing::Invariant => input_sigs.push(hash_of(("invariant", i, p.signature))),
                            Timing::Delayed(d) => {
                                let reference = *block_delay[b].get_or_insert(d);
                                input_sigs.push(hash_of((
                                    "delayed",
                                    i,
                                    p.signature,
                                    quantized_delay(d - reference, cycle),
                                )));
                            }
                        }
                    }
                }
            }
        }
        if !ok {
            consistent[b] = false;
        }
        for &o in &section.outputs {
            phases[b][o] = Some(if ok {
                let timing = block_delay[b].map_or(Timing::Invariant, Timing::Delayed);
                Phase { signature: hash_of((spec, si, o, &input_sigs)), timing, angle: None }
            } else {
                unique(b, o)
            });
        }
    }

    // Group equal blocks.
    let mut slaves = vec![None; n];
    let mut masters: HashMap<u64, (usize, f64)> = HashMap::new();
    for b in 0..n {
        let delay = match block_delay[b] {
            Some(d) if shiftable[b] && consistent[b] => d,
            _ => continue,
        };
        let signature = hash_of(phases[b].iter().map(|p| p.map(|p| p.signature)).collect::<Vec<_>>());
        match masters.get(&signature) {
            None => {
                masters.insert(signature, (b, delay));
            }
            Some(&(m, md)) => {
                let rel = (delay - md).rem_euclid(cycle);
                let steps = rel / step;
                let rounded = steps.round();
                if (steps - rounded).abs() < 1e-6 && rounded >= 1.0 && rounded < (cycle / step).round() {
                    slaves[b] = Some(Slave { master: m, delay_steps: rounded as usize, delay: rel });
                }
            }
        }
    }
    slaves
}
