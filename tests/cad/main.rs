//! Tests of `cad`: slices, the 3D decomposition and its committed certificates, point location, overlay, figures.
//! One binary per module (fewer links than one per file); each file below is one area.

mod bivariate;
mod cusp_curves;
mod cusp_tubes;
mod decomposition_3d;
mod decomposition_3d_cert;
mod dvcache;
mod locate3;
mod modgcd;
mod om1_projection;
mod overlay;
mod slice;
mod slice_figure;
