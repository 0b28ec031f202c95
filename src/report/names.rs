//! The names of result folders and report files: a sweep's per-point directories, one directory
//! and one HTML report per oil when several oils are swept, and the folder of a failed run's
//! completed cycles.

use std::path::{Path, PathBuf};

use crate::study::RunResult;

/// Name of the per-point directory of a sweep: `point_1200rpm_090degC`, with `_load0.500`
/// for a fired point.
pub fn point_dir_name(r: &RunResult) -> String {
    let op = &r.summary.operating_point;
    match op.mode {
        tribograph_components::block::EngineMode::Motored => {
            format!("point_{:04.0}rpm_{:03.0}degC", op.speed_rpm, op.oil_temperature_deg_c)
        }
        tribograph_components::block::EngineMode::Fired => {
            format!("point_{:04.0}rpm_{:03.0}degC_load{:.3}", op.speed_rpm, op.oil_temperature_deg_c, op.load)
        }
    }
}

/// The results directory of one oil of a sweep over `oils` oils: `dir` itself for one oil,
/// `dir/<oil>` for several.
pub fn oil_sweep_dir(dir: &Path, oil: &str, oils: usize) -> PathBuf {
    if oils == 1 {
        dir.to_path_buf()
    } else {
        dir.join(oil)
    }
}

/// The HTML report of one oil of a sweep over `oils` oils: `FILE.html` for one oil,
/// `FILE-<oil>.html` for several (`sweep-<oil>.html` if `file` has no stem).
pub fn oil_report_file(file: &Path, oil: &str, oils: usize) -> PathBuf {
    if oils == 1 {
        file.to_path_buf()
    } else {
        let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("sweep");
        file.with_file_name(format!("{stem}-{oil}.html"))
    }
}

/// Where the results of a failed run's completed cycles go: `dir/partial`.
pub fn partial_dir(dir: &Path) -> PathBuf {
    dir.join("partial")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_oil_keeps_the_given_names_several_get_one_each() {
        assert_eq!(oil_sweep_dir(Path::new("out"), "model", 1), Path::new("out"));
        assert_eq!(oil_sweep_dir(Path::new("out"), "sae_10w30", 2), Path::new("out/sae_10w30"));
        assert_eq!(oil_report_file(Path::new("r/map.html"), "model", 1), Path::new("r/map.html"));
        assert_eq!(oil_report_file(Path::new("r/map.html"), "sae_10w30", 2), Path::new("r/map-sae_10w30.html"));
        assert_eq!(oil_report_file(Path::new("map"), "model", 3), Path::new("map-model.html"));
        assert_eq!(partial_dir(Path::new("out")), Path::new("out/partial"));
    }
}
