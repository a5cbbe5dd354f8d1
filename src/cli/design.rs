//! `--g G --h H`: the robot's design on every subcommand that uses the robot (default the
//! paper's g = h = 1). Exact positive rationals; only h/g matters up to scale (docs/math.md).
use super::CliError;
use crate::robot::Design;

#[derive(clap::Args, Debug, Clone)]
pub struct DesignArgs {
    /// Base circumradius g (exact, > 0; e.g. 1, 3/2, 0.75); default 1.
    #[arg(long, allow_hyphen_values = true)]
    pub g: Option<String>,
    /// Platform circumradius h (exact, > 0); default 1.
    #[arg(long, allow_hyphen_values = true)]
    pub h: Option<String>,
}

impl DesignArgs {
    /// The design (g = h = 1 where not given).
    pub fn design(&self) -> Result<Design, CliError> {
        let read = |flag: &str, v: &Option<String>| {
            crate::robot::parse_positive_rational(v.as_deref().unwrap_or("1")).map_err(|e| CliError::usage(format!("--{flag}: {e}")))
        };
        Design::new(read("g", &self.g)?, read("h", &self.h)?).map_err(CliError::usage)
    }
    /// The design if --g or --h was given (for commands that otherwise take it from a file).
    pub fn given(&self) -> Result<Option<Design>, CliError> {
        if self.g.is_none() && self.h.is_none() {
            return Ok(None);
        }
        self.design().map(Some)
    }
}

/// Parses g and h (exact positive rationals); a one-line usage error otherwise.
pub fn parse_design(g: &str, h: &str) -> Result<Design, CliError> {
    let g = crate::robot::parse_positive_rational(g).map_err(|e| CliError::usage(format!("g: {e}")))?;
    let h = crate::robot::parse_positive_rational(h).map_err(|e| CliError::usage(format!("h: {e}")))?;
    Design::new(g, h).map_err(CliError::usage)
}

/// Refuses a stored result (a decomposition, a certificate) of another design than the one given.
pub fn check_same_design(given: Option<&Design>, stored: &Design, what: &str) -> Result<(), CliError> {
    match given {
        Some(d) if d != stored => Err(CliError::usage(format!(
            "{what} is for g = {}, h = {}, not the given g = {}, h = {}",
            stored.g, stored.h, d.g, d.h
        ))),
        _ => Ok(()),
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
