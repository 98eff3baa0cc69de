//! Helpers for the `softgl` command and the test harness (no GL state here).
pub mod build;
pub mod cli;
pub mod compare;
pub mod contact_sheet;
pub mod grade;
pub mod home;
pub mod install;
pub mod libdir;
pub mod link_hint;
pub mod picture_format;
pub mod run;
pub mod warden;
