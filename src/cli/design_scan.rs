//! `rps3 design-scan`: the DV (proven), the largest certified count on slices and the cusps, per
//! design h/g (g = 1) and mode; a table, JSON and a figure (see `report::design_scan`).
use super::{CliError, CliResult};
use crate::report::design_scan::{design_scan, plot_scan, scan_table, ScanSpec};

#[derive(clap::Args, Debug)]
pub struct DesignScanArgs {
    /// Ratios h/g, comma separated (exact positive rationals; g = 1).
    #[arg(long, default_value = "1/4,1/2,3/4,1,3/2,2,3", allow_hyphen_values = true)]
    pub ratios: String,
    /// Slices rho1 = t (1 + h/g) / 2 for these t (2, 3, 4: rho1 = 2, 3, 4 for h/g = 1).
    #[arg(long, default_value = "2,3,4", allow_hyphen_values = true)]
    pub slices: String,
    /// Print the scan as JSON (schema rps3/design-scan/1) instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the JSON to FILE as well.
    #[arg(long, value_name = "FILE")]
    pub out: Option<std::path::PathBuf>,
    /// Write the figure (SVG).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
}

fn list(name: &str, text: &str) -> Result<Vec<rug::Rational>, CliError> {
    let v: Vec<rug::Rational> = text
        .split(',')
        .map(|t| crate::robot::parse_positive_rational(t.trim()).map_err(|e| CliError::usage(format!("--{name}: {e}"))))
        .collect::<Result<_, _>>()?;
    if v.is_empty() || v.len() > 40 {
        return Err(CliError::usage(format!("--{name}: give 1 to 40 values")));
    }
    Ok(v)
}

pub fn run(a: &DesignScanArgs) -> CliResult {
    let spec = ScanSpec { ratios: list("ratios", &a.ratios)?, slice_factors: list("slices", &a.slices)? };
    let scan = design_scan(&spec).map_err(CliError::usage)?;
    let json = serde_json::to_string_pretty(&scan).map_err(|e| CliError::invalid(e.to_string()))?;
    if let Some(p) = &a.out {
        crate::cert::write_text_atomic(p, &(json.clone() + "\n")).map_err(CliError::usage)?;
    }
    if let Some(p) = &a.plot {
        plot_scan(&scan, p).map_err(CliError::usage)?;
    }
    if a.json {
        println!("{json}");
    } else {
        print!("{}", scan_table(&scan));
        println!("time {:.1} s; claims: --json prints what each column proves", scan.seconds);
    }
    // a mode without a proven DV is undecided for this scan
    let undecided = scan.designs.iter().flat_map(|d| &d.modes).any(|m| !m.dv.proven || m.slices.iter().any(|s| s.undecided > 0));
    Ok(if undecided { super::exit::UNDECIDED } else { super::exit::OK })
}
