//! `--g G --h H`: the robot's design on every subcommand that uses the robot (default the
//! paper's g = h = 1). Exact positive rationals; only h/g matters up to scale (docs/math.md).
use super::CliError;
use crate::robot::Design;

#[derive(clap::Args, Debug, Clone)]
pub struct DesignArgs {
    /// Base circumradius g (exact, > 0).
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub g: String,
    /// Platform circumradius h (exact, > 0).
    #[arg(long, default_value = "1", allow_hyphen_values = true)]
    pub h: String,
}

impl DesignArgs {
    pub fn design(&self) -> Result<Design, CliError> {
        super::solve::parse_design(&self.g, &self.h)
    }
}

/// The proven DV of the design's mode (computed and proven in this run for a design other than
/// g = h = 1, about 1 s): exit 3 when it cannot be, since every decomposition rests on it.
pub fn proven_dv(design: &Design, om: crate::robot::Om) -> Result<std::sync::Arc<crate::cad::dvcache::ProvenDv>, CliError> {
    crate::cad::dvcache::proven_dv(design, om).map_err(|e| CliError::undecided(format!("{e}; nothing is claimed for this design")))
}

/// "g = 1, h = 2", and for a design with fractions the integer design its DV is proven through.
pub fn design_line(design: &Design, proven: Option<&crate::cad::dvcache::ProvenDv>) -> String {
    let mut s = format!("design g = {}, h = {} (h/g = {})", design.g, design.h, design.ratio());
    if let Some(p) = proven.filter(|p| p.certificate_design != *design) {
        s += &format!("; DV proven for g = {}, h = {} and rescaled (the scaling law)", p.certificate_design.g, p.certificate_design.h);
    }
    s
}
