//! Tests of `workspace`: aspects, walls, characteristic surfaces, paths, regions, certified slices.
//! One binary per module (fewer links than one per file); each file below is one area.

mod aspect_walls;
mod aspects_cover;
mod aspects_cube;
mod characteristic;
mod path_certificates;
mod regions;
mod separation;
mod slice_cert;
