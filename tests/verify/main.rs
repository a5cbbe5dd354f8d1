//! Tests of `verify`: the checker: adversarial and tampered certificates, gzip input, schema strings, mutation testing, fuzz properties.
//! One binary per module (fewer links than one per file); each file below is one area.

mod adversarial_aspects;
mod adversarial_dkp;
mod adversarial_path;
mod adversarial_slice;
mod cad3;
mod fuzz_props;
mod gzip_input;
mod kind_schema;
mod mutation_dkp;
mod mutation_kinds;
mod tamper;
