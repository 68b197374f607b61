//! Reports: the verdict table (text), JSON, Markdown, HTML with MathML, the
//! errata table of the paper's equations, and SVG figures.

pub mod box_view;
pub mod boxed;
pub mod bundle;
pub mod console;
pub mod errata;
pub mod files;
pub mod html;
pub mod json;
pub mod markdown;
pub mod math;
pub mod mathml;
pub mod svg;
pub mod table;
pub mod view;
