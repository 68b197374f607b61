//! `tetrapair pose`: the pose for a given axis and angle.
