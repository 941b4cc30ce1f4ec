//! What every edition's state machine has in common: one bit per state, a mask of bits per
//! function, the states' names for messages. Each edition declares its states (from its
//! standard) with [`edition_states!`] and writes its masks with `State::mask`.

/// A state of one edition's state machine.
pub trait EditionState: Copy + Eq + std::fmt::Debug + 'static {
    /// Every state, in the standard's order (the order of [`describe`]).
    const ALL: &'static [Self];
    /// The standard's name of the state, as messages show it.
    fn name(self) -> &'static str;
    /// Its bit (the editions' bits are disjoint, so an FMU state of one is refused by the other).
    fn bit(self) -> u32;
}

/// The state whose bit is `bit`, if the edition has one.
pub fn from_bit<S: EditionState>(bit: u32) -> Option<S> {
    S::ALL.iter().copied().find(|s| s.bit() == bit)
}

/// Names of the states in a mask, for messages.
pub fn describe<S: EditionState>(mask: u32) -> String {
    S::ALL
        .iter()
        .filter(|s| mask & s.bit() != 0)
        .map(|s| s.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Declares an edition's `State` enum, each discriminant its bit and each name its variant's,
/// with `name`, `bit`, `from_bit`, the `mask` of a list of states and [`EditionState`].
macro_rules! edition_states {
    (
        $(#[$meta:meta])*
        pub enum $State:ident {
            $( $(#[$vmeta:meta])* $Variant:ident = $bit:expr, )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[repr(u32)]
        pub enum $State {
            $( $(#[$vmeta])* $Variant = $bit, )+
        }

        impl $State {
            pub fn name(self) -> &'static str {
                match self {
                    $( $State::$Variant => stringify!($Variant), )+
                }
            }

            #[inline]
            pub fn bit(self) -> u32 {
                self as u32
            }

            pub fn from_bit(bit: u32) -> Option<$State> {
                $crate::fmi::adapter::states::from_bit(bit)
            }

            /// The mask of the states listed (a function's allowed states).
            pub const fn mask(states: &[$State]) -> u32 {
                let mut bits = 0;
                let mut i = 0;
                while i < states.len() {
                    bits |= states[i] as u32;
                    i += 1;
                }
                bits
            }
        }

        impl $crate::fmi::adapter::states::EditionState for $State {
            const ALL: &'static [$State] = &[$( $State::$Variant, )+];

            fn name(self) -> &'static str {
                $State::name(self)
            }

            #[inline]
            fn bit(self) -> u32 {
                self as u32
            }
        }
    };
}
pub(crate) use edition_states;
