//! The yardstick of the master's cost: the same instances, wired the same
//! way, stepped by the plainest loop there is. Every signal is evaluated
//! before the clock starts (a table per input), nothing is logged, and a
//! step is only the FMUs' own calls: fmi2SetReal, fmi2DoStep and
//! fmi2GetReal of each instance in the system's order, with the values
//! copied from output to input. The time of [`Bare::run`] is thus the raw
//! sum of the FMUs' calls, which the master's run is measured against
//! (docs/master-overhead.md).

use crate::Error;
use crate::system::{Source, System};
use fmi2_host::FmiError;

/// Where the bare loop takes an input's value from.
enum Link {
    /// Output `slot` of node `node`, as it was last read.
    Output { node: usize, slot: usize },
    /// Column `column` of the table of signal values.
    Table { column: usize },
}

/// A system made ready for the bare loop (see the module's documentation).
pub struct Bare {
    system: System,
    t0: f64,
    t_end: f64,
    h: f64,
    steps: usize,
    links: Vec<Vec<Link>>,
    /// The signals' values, `steps` per column, at the start of each step.
    table: Vec<f64>,
}

impl Bare {
    /// Prepares `system` for a run from t0 to t_end with step h: the
    /// signals are evaluated here, so that [`Bare::run`] only calls FMUs.
    pub fn new(system: System, t0: f64, t_end: f64, h: f64) -> Bare {
        let steps = ((t_end - t0) / h).round() as usize;
        let mut table = Vec::new();
        let mut links = Vec::new();
        for n in &system.nodes {
            let mut node_links = Vec::new();
            for source in &n.input_sources {
                node_links.push(match source {
                    Source::Output { node, slot } => Link::Output { node: *node, slot: *slot },
                    Source::Signal { signal, order } => {
                        let column = table.len() / steps.max(1);
                        table.extend((0..steps).map(|k| order.of(signal.as_ref(), t0 + k as f64 * h)));
                        Link::Table { column }
                    }
                });
            }
            links.push(node_links);
        }
        Bare { system, t0, t_end, h, steps, links, table }
    }

    /// The number of communication steps of the run.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Initializes the instances (as the master does), steps them bare to
    /// the end and terminates them; returns the last values of the outputs
    /// the system reads, node by node, so that the work cannot be elided.
    pub fn run(mut self) -> Result<Vec<Vec<f64>>, Error> {
        let result = self.steps_bare();
        result?;
        Ok(self.system.nodes.iter().map(|n| n.output_values.clone()).collect())
    }

    fn steps_bare(&mut self) -> Result<(), FmiError> {
        self.system.initialize(self.t0, self.t_end)?;
        let nodes = &mut self.system.nodes;
        for k in 0..self.steps {
            let t = self.t0 + k as f64 * self.h;
            for i in 0..nodes.len() {
                for (j, link) in self.links[i].iter().enumerate() {
                    let v = match *link {
                        Link::Output { node, slot } => nodes[node].output_values[slot],
                        Link::Table { column } => self.table[column * self.steps + k],
                    };
                    nodes[i].input_values[j] = v;
                }
                let n = &mut nodes[i];
                if !n.input_vrs.is_empty() {
                    n.instance.set_real(&n.input_vrs, &n.input_values)?;
                }
                n.instance.do_step(t, self.h)?;
                if !n.output_vrs.is_empty() {
                    n.instance.get_real(&n.output_vrs, &mut n.output_values)?;
                }
            }
        }
        for n in nodes.iter_mut() {
            n.instance.terminate()?;
        }
        Ok(())
    }
}
