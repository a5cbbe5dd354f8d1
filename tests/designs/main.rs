//! Tests of `designs`: other designs (g, h): the design scan and the whole pipeline.
//! One binary per module (fewer links than one per file); each file below is one area.

mod pipeline;
mod scan;
