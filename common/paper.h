// The source paper's figures, each once, with the section it comes from
// (../shared/paper/hexapod-flexure-paper.txt). Values are in the unit named beside them (the unit
// the paper prints them in), so that a report can quote them as the paper does; convert with
// common/units.h where SI is needed.
#pragma once

namespace hexbench::paper {

struct Figure {
  double value;
  const char* printed;  // as the paper prints it ("133.0"), for reports that quote it
  const char* unit;
  const char* section;
};

// Section 2: system architecture.
inline constexpr Figure kPayloadMass{1.2, "1.2", "t", "2"};
inline constexpr Figure kScrewLead{1.0, "1", "mm", "2"};

// Section 3: the flexure hinge (FEA).
inline constexpr Figure kHingeAxialStiffness{3.15e8, "3.15e8", "N/m", "3"};
inline constexpr Figure kHingeBendingStiffness{1.17e3, "1.17e3", "N·m/rad", "3"};
inline constexpr Figure kHingeRotationLimit{2.5, "2.5", "deg", "3"};
inline constexpr Figure kHingeStressAtLimit{574.0, "574", "MPa", "3"};
inline constexpr Figure kRequiredSafetyFactor{1.4, "1.4", "", "3"};
inline constexpr Figure kCheckPointDistance{64.1, "64.1", "mm", "3"};  // OF, Fig. 3(b)

// Section 5: co-simulation. Table 3 bounds: [translation move | rotation move] × [alone | 1.2 t].
inline constexpr Figure kSimulatedLateralStiffness{139.71, "139.71", "N/µm", "5"};
inline constexpr Figure kTranslationMoveError{4.0, "4.0", "µm", "5"};
inline constexpr Figure kTranslationMoveParasitic{0.6, "0.6", "arcsec", "5"};
inline constexpr Figure kTranslationMoveErrorLoaded{17.20, "17.20", "µm", "5"};
inline constexpr Figure kTranslationMoveParasiticLoaded{0.65, "0.65", "arcsec", "5"};
inline constexpr Figure kRotationMoveError{0.65, "0.65", "arcsec", "5"};
inline constexpr Figure kRotationMoveParasitic{1.3, "1.3", "µm", "5"};
inline constexpr Figure kRotationMoveErrorLoaded{0.65, "0.65", "arcsec", "5"};
inline constexpr Figure kRotationMoveParasiticLoaded{17.16, "17.16", "µm", "5"};
inline constexpr Figure kTable3Translation{6.0, "6", "mm", "5"};
inline constexpr Figure kTable3Rotation{0.6, "0.6", "deg", "5"};

// Section 6.1: the laser displacement sensor.
inline constexpr Figure kSensorResolution{0.03, "0.03", "µm", "6.1"};
inline constexpr Figure kSensorLinearError{0.03, "0.03", "%", "6.1"};
inline constexpr Figure kSensorRange{2.0, "2", "mm", "6.1"};

// Section 6.2: measured lateral stiffness and the requirement.
inline constexpr Figure kMeasuredLateralStiffnessX{131.6, "131.6", "N/µm", "6.2"};
inline constexpr Figure kMeasuredLateralStiffnessY{133.0, "133.0", "N/µm", "6.2"};
inline constexpr Figure kRequiredLateralStiffness{80.0, "80", "N/µm", "6.2"};

// Section 6.3: resolution (the abstract's "0.3 mm" is a typo for µm).
inline constexpr Figure kTranslationResolution{0.3, "0.3", "µm", "6.3"};
inline constexpr Figure kRotationResolution{0.5, "0.5", "arcsec", "6.3"};

// Section 6.4: bidirectional repeatability (±) and its steps.
inline constexpr Figure kTranslationRepeatability{0.5, "0.5", "µm", "6.4"};
inline constexpr Figure kRotationRepeatability{0.5, "0.5", "arcsec", "6.4"};
inline constexpr Figure kRepeatabilityTranslationStep{0.5, "0.5", "mm", "6.4"};
inline constexpr Figure kRepeatabilityRotationStep{1250.0, "1250", "arcsec", "6.4"};

}  // namespace hexbench::paper
