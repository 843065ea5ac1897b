//! Importing FMI 2.0 FMUs. For now: the host-side logger callback every importer needs.

pub mod logger;
