//! Reports: the verdict table (text), JSON, and later Markdown and SVG.

pub mod console;
pub mod json;
pub mod table;
