//! The topology graph as a figure (issues #7, #14): a layered radial
//! layout. BP sits in the middle; the poses one motion from BP (CP, TV,
//! TF) on the first ring; the CBPs and the RBPs on the second ring (each
//! CBP between its two CPs, each RBP outward of its TF); the translated
//! CBPs on the third ring and the poses reached from them by type 2 on the
//! fourth, each family in its CBP's sector. Edges are straight lines,
//! coloured by kind, dashed where the motion passes a pole of its
//! translation on the way; the legend lists each kind of edge with its
//! angles and its own colour (one colour per kind), so no label sits on
//! an edge.
//!
//! **Invariant:** no two node boxes or texts overlap and no edge crosses a
//! node box other than its own two ends (`tests/paper/report.rs` measures
//! the SVG, the browser test the rendered page).
//!
//! Canonical form: drawn from the proof family's [`TopologyData`] (nodes
//! and edges in their canonical order), coordinates with two decimals
//! ([`super::num`]); deterministic to the byte. Positions and the angles
//! shown are display values (floating point); every edge was checked
//! exactly before it got here.

use super::{num, Doc, Figure};
use crate::mechanism::topology::{round, Edge as TopologyEdge};
use crate::proof::TopologyData;
use std::collections::BTreeMap;

/// Node label font size (px).
const FONT: f64 = 9.0;
/// The width of one character as a fraction of the font size (a generous
/// estimate for sans-serif, used for the boxes and by the overlap test).
pub const CHAR_W: f64 = 0.6;
const BOX_H: f64 = 16.0;
const PAD: f64 = 8.0;
/// Ring radii (vertical; horizontal radii are stretched by `STRETCH`).
const RINGS: [f64; 5] = [0.0, 280.0, 380.0, 520.0, 680.0];
const STRETCH: f64 = 1.5;
/// Angular step between neighbours on ring 1, ring 3 and ring 4 (degrees).
const STEP1: f64 = 10.0;
const STEP3: f64 = 12.0;
const STEP4: f64 = 7.0;
const MARGIN: f64 = 20.0;
/// Height of the title and legend block above the drawing.
const HEAD: f64 = 30.0;

/// The width of a node box for `name`.
pub fn box_width(name: &str) -> f64 {
    name.chars().count() as f64 * FONT * CHAR_W + PAD
}

/// The layout class of a node: its class, with translated CBPs apart.
fn layer_class(name: &str, class: &str) -> &'static str {
    match class {
        "BP" => "BP",
        "CBP" if name.contains("+(") => "CBP+b",
        "CBP" => "CBP",
        "CP" => "CP",
        "TV" => "TV",
        "TF" => "TF",
        "RBP" => "RBP",
        _ => "pose",
    }
}

/// The axis letter a CBP, CP or translated CBP belongs to (`CBP x`,
/// `CP x+90`, `CBP x +(0,0,4)`).
fn axis_letter(name: &str) -> Option<char> {
    let rest = name.strip_prefix("CBP ").or_else(|| name.strip_prefix("CP "))?;
    rest.chars().next().filter(|c| matches!(c, 'x' | 'y' | 'z'))
}

/// The axis perpendicular to a TV's face diagonal `TV (1,1,0)`: the
/// coordinate that is zero.
fn zero_axis(name: &str) -> Option<char> {
    let inner = name.split('(').nth(1)?.split(')').next()?;
    let zero = inner.split(',').position(|c| c.trim() == "0")?;
    ['x', 'y', 'z'].get(zero).copied()
}

/// The centre angle (degrees, SVG orientation: clockwise from +x) of the
/// sector of each CBP axis.
fn sector(axis: char) -> f64 {
    match axis {
        'x' => 180.0,
        'y' => 300.0,
        _ => 60.0,
    }
}

struct Layout {
    /// Node name → centre, in drawing coordinates before the shift.
    at: BTreeMap<String, (f64, f64)>,
}

impl Layout {
    fn put(&mut self, name: &str, angle_deg: f64, ring: usize) {
        if self.at.contains_key(name) {
            return;
        }
        let a = angle_deg.to_radians();
        let r = RINGS[ring];
        self.at.insert(name.to_string(), (STRETCH * r * a.cos(), r * a.sin()));
    }
}

fn targets<'a>(edges: &'a [TopologyEdge], from: &'a str) -> impl Iterator<Item = &'a str> + 'a {
    edges.iter().filter(move |e| e.from == from).map(|e| e.to.as_str())
}

fn layout(t: &TopologyData) -> Layout {
    let mut l = Layout { at: BTreeMap::new() };
    let class: BTreeMap<&str, &str> =
        t.nodes.iter().map(|n| (n.name.as_str(), layer_class(&n.name, n.class.name()))).collect();
    let of = |c: &str| -> Vec<&str> { t.nodes.iter().map(|n| n.name.as_str()).filter(|n| class[n] == c).collect() };
    for n in of("BP") {
        l.put(n, 0.0, 0);
    }
    let tfs = of("TF");
    for (k, axis) in ['x', 'y', 'z'].into_iter().enumerate() {
        let c = sector(axis);
        // Ring 1: two TVs, CP +90, a gap for the BP–CBP edge, CP −90, two TVs.
        let tvs: Vec<&str> = of("TV").into_iter().filter(|n| zero_axis(n) == Some(axis)).collect();
        let cps: Vec<&str> = of("CP").into_iter().filter(|n| axis_letter(n) == Some(axis)).collect();
        let half = tvs.len() / 2;
        let mut slots: Vec<Option<&str>> = tvs[..half].iter().map(|n| Some(*n)).collect();
        let (plus, minus): (Vec<&str>, Vec<&str>) = cps.iter().partition(|n| n.contains('+'));
        slots.extend(plus.iter().map(|n| Some(*n)));
        slots.push(None);
        slots.extend(minus.iter().map(|n| Some(*n)));
        slots.extend(tvs[half..].iter().map(|n| Some(*n)));
        let mid = slots.iter().position(Option::is_none).unwrap_or(0) as f64;
        for (i, n) in slots.iter().enumerate() {
            if let Some(n) = n {
                l.put(n, c + (i as f64 - mid) * STEP1, 1);
            }
        }
        // Ring 2: the CBP; rings 3 and 4: its translation family.
        for cbp in of("CBP").into_iter().filter(|n| axis_letter(n) == Some(axis)) {
            l.put(cbp, c, 2);
            let moved: Vec<&str> = targets(&t.edges, cbp).filter(|n| class.get(n) == Some(&"CBP+b")).collect();
            let m = moved.len() as f64;
            for (i, n) in moved.iter().enumerate() {
                l.put(n, c + (i as f64 - (m - 1.0) / 2.0) * STEP3, 3);
            }
            let poses: Vec<&str> = moved.iter().flat_map(|n| targets(&t.edges, n)).collect();
            let p = poses.len() as f64;
            for (i, n) in poses.iter().enumerate() {
                l.put(n, c + (i as f64 - (p - 1.0) / 2.0) * STEP4, 4);
            }
        }
        // Between this sector and the next: a third of the TFs, each with
        // its RBP outward.
        let group: Vec<&str> = tfs.iter().copied().skip(k).step_by(3).collect();
        let g = group.len() as f64;
        for (i, n) in group.iter().enumerate() {
            let a = c + 60.0 + (i as f64 - (g - 1.0) / 2.0) * STEP1;
            l.put(n, a, 1);
            for r in targets(&t.edges, n).filter(|x| class.get(x) == Some(&"RBP")) {
                l.put(r, a, 2);
            }
        }
    }
    // Anything else (a class this layout does not know) on the outer ring.
    let rest: Vec<&str> = t.nodes.iter().map(|n| n.name.as_str()).filter(|n| !l.at.contains_key(*n)).collect();
    let k = rest.len().max(1) as f64;
    for (i, n) in rest.iter().enumerate() {
        l.put(n, 360.0 * i as f64 / k, 4);
    }
    l
}

/// One colour per kind of edge (a line of the legend), in legend order;
/// kinds past the palette repeat it (the paper's cube has nine).
const PALETTE: [&str; 12] = [
    "#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
    "#393b79", "#637939",
];

/// The kind of an edge: its motion and the layout classes of its ends.
type Kind = (String, String, String);

fn kind(class: &BTreeMap<&str, &str>, e: &TopologyEdge) -> Option<Kind> {
    let (a, b) = (class.get(e.from.as_str())?, class.get(e.to.as_str())?);
    Some((e.motion.name().to_string(), a.to_string(), b.to_string()))
}

fn classes(t: &TopologyData) -> BTreeMap<&str, &str> {
    t.nodes.iter().map(|n| (n.name.as_str(), layer_class(&n.name, n.class.name()))).collect()
}

fn fill(class: &str) -> &'static str {
    match class {
        "BP" => "#fff2cc",
        "CBP" => "#dae8fc",
        "CP" => "#d5e8d4",
        "TV" => "#e1d5e7",
        "TF" => "#f8cecc",
        "RBP" => "#ffe6cc",
        _ => "#f5f5f5",
    }
}

fn motion_name(m: &str) -> String {
    match m.strip_prefix("type") {
        Some(k) => format!("type {k}"),
        None => m.to_string(),
    }
}

/// An angle for the legend: `±90°`, `180°`, `54.74°`.
fn angle_text(angles: &[f64]) -> String {
    let fmt = |a: f64| num(a).trim_end_matches('0').trim_end_matches('.').to_string();
    let mut abs: Vec<String> = angles.iter().map(|a| fmt(a.abs())).collect();
    abs.dedup();
    let signed =
        |s: &str| angles.iter().any(|a| *a < 0.0 && fmt(-a) == s) && angles.iter().any(|a| *a > 0.0 && fmt(*a) == s);
    abs.iter()
        .map(|s| if signed(s) && s != "180" { format!("±{s}°") } else { format!("{s}°") })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The legend lines: one per kind of edge (motion, source class, target
/// class), with the angles of its edges, whether it passes a pole, and its
/// own colour, in edge order.
fn legend(t: &TopologyData) -> Vec<(Kind, String, &'static str, bool)> {
    let class = classes(t);
    let label = |c: &str| {
        match c {
            "CBP+b" => "translated CBP",
            "pose" => "type 2 pose from a translated CBP",
            c => c,
        }
        .to_string()
    };
    let mut keys: Vec<(String, String, String)> = Vec::new();
    let mut angles: BTreeMap<(String, String, String), (Vec<f64>, bool)> = BTreeMap::new();
    for e in &t.edges {
        let Some(key) = kind(&class, e) else { continue };
        if !angles.contains_key(&key) {
            keys.push(key.clone());
        }
        let slot = angles.entry(key).or_insert((Vec::new(), false));
        let angle = round(e.angle_deg);
        if !slot.0.contains(&angle) {
            slot.0.push(angle);
        }
        slot.1 |= !e.continuous;
    }
    keys.into_iter()
        .enumerate()
        .map(|(i, k)| {
            let (mut a, pole) = angles[&k].clone();
            a.sort_by(|x, y| x.abs().total_cmp(&y.abs()).then(x.total_cmp(y)));
            let what = if k.0 == "translation" {
                format!("translation: {} → {}", label(&k.1), label(&k.2))
            } else {
                let pole = if pole { ", passing the pole of the translation at 90° (dashed)" } else { "" };
                format!(
                    "{}: {} → {} at {} from the motion's origin{pole}",
                    motion_name(&k.0),
                    label(&k.1),
                    label(&k.2),
                    angle_text(&a)
                )
            };
            (k, what, PALETTE[i % PALETTE.len()], pole)
        })
        .collect()
}

/// The topology figure, computed from the exact catalog (the same graph
/// as the `topology` proof family's topology data).
pub fn figure() -> crate::error::Result<Option<Figure>> {
    let cat = crate::mechanism::poses::catalog::cube_catalog()?;
    let (_, data, _) = crate::proof::families::topology::topology_data(cat)?;
    Ok(topology_figure(&data))
}

/// The figure drawn from the topology data, or `None` when it has no nodes.
pub fn topology_figure(topology: &TopologyData) -> Option<Figure> {
    if topology.nodes.is_empty() {
        return None;
    }
    let l = layout(topology);
    let legend = legend(topology);
    // Shift so that every box lies inside the margin, below the title.
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (n, (x, y)) in &l.at {
        let w = box_width(n) / 2.0;
        x0 = x0.min(x - w);
        x1 = x1.max(x + w);
        y0 = y0.min(y - BOX_H / 2.0);
        y1 = y1.max(y + BOX_H / 2.0);
    }
    let (dx, dy) = (MARGIN - x0, MARGIN + HEAD - y0);
    let at = |n: &str| l.at.get(n).map(|(x, y)| (x + dx, y + dy));
    let width = x1 - x0 + 2.0 * MARGIN;
    let height = y1 - y0 + 2.0 * MARGIN + HEAD;
    let mut doc = Doc::new(width, height);
    doc.text(
        (MARGIN, MARGIN + 4.0),
        "Topology of the singular poses: every edge a closed-form motion checked exactly",
        "font-size=\"14\"",
    );
    // The legend, in the upper left corner (empty in this layout).
    for (k, (_, text, colour, dashed)) in legend.iter().enumerate() {
        let y = MARGIN + HEAD + 14.0 * k as f64;
        let dash = if *dashed { " stroke-dasharray=\"4,3\"" } else { "" };
        doc.line(
            (MARGIN, y - 3.0),
            (MARGIN + 24.0, y - 3.0),
            &format!("stroke=\"{colour}\" stroke-width=\"1.5\"{dash}"),
        );
        doc.text((MARGIN + 30.0, y), text, "font-size=\"10\" fill=\"#333333\"");
    }
    doc.raw("<g id=\"topology-edges\">");
    let class = classes(topology);
    for e in &topology.edges {
        let (Some(a), Some(b)) = (at(&e.from), at(&e.to)) else { continue };
        let dash = if !e.continuous { " stroke-dasharray=\"4,3\"" } else { "" };
        let colour = kind(&class, e).and_then(|k| legend.iter().find(|l| l.0 == k).map(|l| l.2)).unwrap_or("#7f7f7f");
        doc.line(a, b, &format!("stroke=\"{colour}\" stroke-width=\"1\"{dash}"));
    }
    doc.raw("</g>\n<g id=\"topology-nodes\">");
    for n in &topology.nodes {
        let Some((x, y)) = at(&n.name) else { continue };
        let w = box_width(&n.name);
        doc.raw(&format!(
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"3\" fill=\"{}\" stroke=\"#333333\" stroke-width=\"0.6\"/>",
            num(x - w / 2.0),
            num(y - BOX_H / 2.0),
            num(w),
            num(BOX_H),
            fill(layer_class(&n.name, n.class.name()))
        ));
        doc.text((x, y + 3.5), &n.name, "font-size=\"9\" text-anchor=\"middle\"");
    }
    doc.raw("</g>");
    let checked = topology.edges.iter().filter(|e| e.checked).count();
    let caption = format!(
        "The topology graph: {} poses (the exact catalog, and the translated CBPs where the type 2 motions from a CBP start) \
         in rings around BP, and {} motion edges, {checked} of them checked exactly in Q(√2, √3); dashed edges pass a pole of \
         their translation. Positions and angles are display values.",
        topology.nodes.len(),
        topology.edges.len()
    );
    Some(Figure { name: "topology.svg".into(), caption, svg: doc.finish("Topology of the singular poses") })
}
