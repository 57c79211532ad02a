//! The platforms an FMU carries a binary for: their folder names under `binaries/` in each standard
//! (FMI 2.0 section 2.1's `linux64`/`win64`, FMI 3.0 section 2.5.1's `<arch>-<sys>` tuples), the
//! library's file extension, and a check that a library file is built for the platform it is
//! packaged as (so a Linux `.so` cannot end up under `win64/`).

use crate::description::Standard;

/// A platform of the FMUs' binaries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Platform {
    X86_64Linux,
    X86_64Windows,
    Aarch64Linux,
}

impl Platform {
    pub const ALL: [Platform; 3] = [Platform::X86_64Linux, Platform::X86_64Windows, Platform::Aarch64Linux];

    /// The name used on the command line: FMI 3.0's platform tuple.
    pub fn name(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "x86_64-linux",
            Platform::X86_64Windows => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    pub fn parse(name: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The platform this program was built for, if the FMUs have one of that kind.
    pub fn host() -> Option<Platform> {
        match (std::env::consts::ARCH, std::env::consts::OS) {
            ("x86_64", "linux") => Some(Platform::X86_64Linux),
            ("x86_64", "windows") => Some(Platform::X86_64Windows),
            ("aarch64", "linux") => Some(Platform::Aarch64Linux),
            _ => None,
        }
    }

    /// The folder under `binaries/` in `standard`; FMI 2.0 names no ARM platform, so an FMI 2.0
    /// FMU carries no aarch64 binary.
    pub fn dir(self, standard: Standard) -> Option<&'static str> {
        match (standard, self) {
            (Standard::Fmi2, Platform::X86_64Linux) => Some("linux64"),
            (Standard::Fmi2, Platform::X86_64Windows) => Some("win64"),
            (Standard::Fmi2, Platform::Aarch64Linux) => None,
            (Standard::Fmi3, p) => Some(p.name()),
        }
    }

    pub fn extension(self) -> &'static str {
        match self {
            Platform::X86_64Windows => "dll",
            Platform::X86_64Linux | Platform::Aarch64Linux => "so",
        }
    }

    /// The platform a shared library's bytes are built for (ELF or PE header), if one of ours.
    pub fn of_library(bytes: &[u8]) -> Option<Platform> {
        let u16_at = |at: usize| bytes.get(at..at + 2).map(|b| u16::from_le_bytes([b[0], b[1]]));
        let u32_at = |at: usize| bytes.get(at..at + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
        if bytes.starts_with(b"\x7fELF") {
            // e_machine (little-endian ELF): EM_X86_64 = 62, EM_AARCH64 = 183.
            return match u16_at(18)? {
                62 => Some(Platform::X86_64Linux),
                183 => Some(Platform::Aarch64Linux),
                _ => None,
            };
        }
        if bytes.starts_with(b"MZ") {
            // The PE header's offset is at 0x3c; its machine field follows the "PE\0\0" signature.
            let pe = u32_at(0x3c)? as usize;
            if bytes.get(pe..pe + 4)? != b"PE\0\0" {
                return None;
            }
            return (u16_at(pe + 4)? == 0x8664).then_some(Platform::X86_64Windows);
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_fmi2_has_no_arm_folder() {
        for p in Platform::ALL {
            assert_eq!(Platform::parse(p.name()), Some(p));
            assert_eq!(p.dir(Standard::Fmi3), Some(p.name()));
        }
        assert_eq!(Platform::parse("win64"), None);
        assert_eq!(Platform::Aarch64Linux.dir(Standard::Fmi2), None);
        assert_eq!(Platform::X86_64Windows.dir(Standard::Fmi2), Some("win64"));
    }

    #[test]
    fn recognises_the_running_program_and_refuses_other_bytes() {
        let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        assert_eq!(Platform::of_library(&exe), Platform::host());
        assert_eq!(Platform::of_library(b"not a library"), None);
        assert_eq!(Platform::of_library(b"MZ"), None);
        let mut elf = vec![0u8; 64];
        elf[..4].copy_from_slice(b"\x7fELF");
        elf[18] = 183;
        assert_eq!(Platform::of_library(&elf), Some(Platform::Aarch64Linux));
        elf[18] = 40; // ARM 32-bit
        assert_eq!(Platform::of_library(&elf), None);
    }
}
