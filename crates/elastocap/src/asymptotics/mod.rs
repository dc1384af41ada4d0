//! Asymptotics of the contact problem: the closed-form limits (Hertz, JKR, liquid; the outer
//! solutions of the matching) at this level, the universal edge function 𝓗 ([`similarity`]),
//! eq. 13 solved by the contact machinery ([`edge`]) and the collapse onto 𝓗 with the matched
//! asymptotics ([`collapse`]).

mod limits;

pub mod collapse;
pub mod edge;
pub mod similarity;

pub use limits::*;
