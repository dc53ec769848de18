//! Every paper's system, one line each: `cosim <paper>`, `cosim sweep
//! --system <key>` and the tests that cover every system find them here.

use cosim::paper::Paper;

pub static PAPERS: &[&dyn Paper] = &[&meller2018::entry::Meller, &takosoglu2020::entry::Takosoglu, &hildebrandt2005::entry::Hildebrandt];

/// The paper whose system key is `key`.
pub fn by_key(key: &str) -> Option<&'static dyn Paper> {
    PAPERS.iter().copied().find(|p| p.key() == key)
}
