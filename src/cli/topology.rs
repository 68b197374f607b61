//! `tetrapair topology`: the graph of singular poses. The graph and its
//! JSON are built in [`crate::proof::families::topology`] and
//! [`crate::mechanism::topology`]; this file handles the arguments and the
//! text and DOT output.

use super::{json_text, Output};

/// Output formats of `topology`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum GraphFormat {
    /// One line per edge, then the components.
    Text,
    /// One JSON object.
    Json,
    /// A graphviz graph.
    Dot,
}

/// Arguments of `topology`.
#[derive(clap::Args, Debug)]
pub struct TopologyArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = GraphFormat::Text)]
    pub format: GraphFormat,
}

/// Run `topology`: status 0 when every edge checked, 1 otherwise.
pub fn run(a: &TopologyArgs) -> Output {
    let built = crate::mechanism::poses::catalog::catalog(crate::field::QMal)
        .and_then(|c| crate::proof::families::topology::topology_data(&c));
    let (graph, value, _) = match built {
        Ok(x) => x,
        Err(e) => {
            let format = if a.format == GraphFormat::Json { super::Format::Json } else { super::Format::Text };
            return Output::error("tetrapair topology", &e.to_string(), format);
        }
    };
    let text = match a.format {
        GraphFormat::Json => json_text(&value),
        GraphFormat::Dot => format!("{}\n", graph.to_dot().trim_end()),
        GraphFormat::Text => {
            let mut out = String::new();
            for e in &graph.edges {
                let mark = if e.checked { "checked" } else { "FAILED" };
                let cont = if e.continuous { "" } else { " (passes a pole)" };
                out += &format!(
                    "{:<18} -> {:<22} {:<28} {}{}\n",
                    e.from,
                    e.to,
                    crate::mechanism::topology::edge_label(e),
                    mark,
                    cont
                );
            }
            for (i, c) in graph.components().iter().enumerate() {
                out += &format!("component {}: {} poses\n", i + 1, c.len());
            }
            for (i, c) in value.real_components.iter().enumerate() {
                let names: Vec<&str> = c.iter().map(String::as_str).collect();
                let shown = if names.len() > 4 { format!("{} poses", names.len()) } else { names.join(", ") };
                out += &format!("real component {} (complete real motions, poles removed): {}\n", i + 1, shown);
            }
            out
        }
    };
    Output::new(text, if graph.all_checked() { 0 } else { 1 })
}
