// A GL 4x4 matrix kept the way the reference (Mesa 22.3.6, src/mesa/math) keeps
// it: the 16 floats, a classification word (what kinds of transform went into
// it, plus "stale" bits), and a lazily computed inverse whose exact bits depend
// on that classification. Lighting consumes the inverse and the classification,
// so both are reproduced bit for bit, including the reference's quirks:
//  * glLoadIdentity resets the floats and the inverse but keeps the old
//    classification bits (they steer later product/inverse choices);
//  * the affine inverse routines leave row 3 of the previous inverse in place;
//  * a failed inversion leaves the identity as "inverse" and marks the matrix
//    singular until a later inversion succeeds.
// Classification and inversion only happen in analyse(); the caller must invoke
// it at the same points the reference does (see the notes at analyse()).
#pragma once

#include <cstdint>

namespace fgl {

class Matrix {
 public:
  // The reference's matrix type, chosen by analyse(); it selects the inverse routine.
  enum class Kind : std::uint8_t {
    General,
    Identity,
    NoRotation3D,
    Perspective,
    Affine2D,
    NoRotation2D,
    Affine3D,
  };

  // Classification bits (the reference's MAT_FLAG_* / MAT_DIRTY_* semantics).
  static constexpr std::uint32_t kProjective = 0x1;  // not known to be affine
  static constexpr std::uint32_t kRotation = 0x2;
  static constexpr std::uint32_t kTranslation = 0x4;
  static constexpr std::uint32_t kUniformScale = 0x8;
  static constexpr std::uint32_t kGeneralScale = 0x10;
  static constexpr std::uint32_t kGeneral3D = 0x20;  // shear or other non-orthogonal 3x3
  static constexpr std::uint32_t kPerspective = 0x40;
  static constexpr std::uint32_t kSingular = 0x80;
  static constexpr std::uint32_t kStaleKind = 0x100;     // Kind must be recomputed
  static constexpr std::uint32_t kStaleFlags = 0x200;    // geometry bits unknown: classify from the floats
  static constexpr std::uint32_t kStaleInverse = 0x400;  // inverse must be recomputed

  Matrix();  // identity, classified identity, inverse identity

  const float* data() const { return m_; }  // 16 floats, column-major m[c*4+r]

  // Analyses if anything is stale, then returns the inverse as the reference has it.
  const float* inverse();
  // The inverse exactly as stored, without analysing (what the reference reads
  // when it dereferences GLmatrix::inv directly).
  const float* storedInverse() const { return inv_; }

  // _math_matrix_analyse: reclassify (from the floats if kStaleFlags, otherwise
  // from the classification bits) if the kind is stale, recompute the inverse if
  // stale, clear the stale bits. A no-op on a fresh matrix.
  // The reference analyses the modelview at glPushMatrix (the matrix being
  // pushed), glClipPlane, glLightfv(GL_SPOT_DIRECTION), glTexGen(GL_EYE_PLANE),
  // glPopAttrib(GL_LIGHTING_BIT) and at state validation (draw) after a
  // modelview change; the projection at glPushMatrix, glPopAttrib(GL_TRANSFORM_BIT),
  // when a user clip plane is (re)computed in clip space (glClipPlane on an
  // enabled plane, glEnable(GL_CLIP_PLANEi)), and at validation after a
  // projection change only if a user clip plane is enabled. Nothing else
  // (glGet, glLightfv(GL_POSITION), forming the MVP product) analyses.
  void analyse();

  // Queries read the classification bits as they are (the reference does not
  // analyse here either); they are meaningful once analyse() has run.
  bool isLengthPreserving() const;  // only rotation/translation bits set
  bool hasRotation() const;         // rotation, shear, perspective or general bits
  bool isGeneralScale() const;
  bool isDirty() const;  // any stale bit set
  bool isIdentity() const { return kind_ == Kind::Identity; }
  bool isGeneral() const { return kind_ == Kind::General; }
  Kind kind() const { return kind_; }
  std::uint32_t flags() const { return flags_; }

  // GL entry points, with the reference's early-outs included:
  void setIdentity();                // glLoadIdentity (classification bits survive)
  void load(const float m[16]);      // glLoadMatrixf; no-op when bitwise equal to the current floats
  void multiply(const float m[16]);  // glMultMatrixf: this = this * m; no-op when m is bitwise identity
  void translate(float x, float y, float z);
  void rotate(float angleDeg, float x, float y, float z);  // no-op for angle 0 or |axis| <= 1e-4
  void scale(float x, float y, float z);
  // Argument validation (GL_INVALID_VALUE cases) is the caller's job; the
  // reference validates after converting the double arguments to float.
  void frustum(float l, float r, float b, float t, float n, float f);
  void ortho(float l, float r, float b, float t, float n, float f);

  // a * b as the reference forms _ModelProjectMatrix = Projection * Modelview:
  // classification = union of both (stale bits included) + kind/inverse stale.
  static Matrix product(const Matrix& a, const Matrix& b);

  // Vector helpers, each sum evaluated left to right without fusing.
  // Point: out[i] = m[i]*p0 + m[4+i]*p1 + m[8+i]*p2 + m[12+i]*p3.
  void transformPoint(const float in[4], float out[4]) const { transformPoint(m_, in, out); }
  static void transformPoint(const float* m16, const float in[4], float out[4]);
  // Direction: upper 3x3, out[i] = m[i]*d0 + m[4+i]*d1 + m[8+i]*d2.
  void transformDirection(const float in[3], float out[3]) const { transformDirection(m_, in, out); }
  static void transformDirection(const float* m16, const float in[3], float out[3]);
  // Row vector times matrix: out[j] = n0*m[4j] + n1*m[4j+1] + n2*m[4j+2].
  static void transformNormal(const float in[3], const float* m16, float out[3]);

  bool operator==(const Matrix& other) const;  // bitwise comparison of data() only
  // Bitwise comparison of everything the reference compares on glPopMatrix
  // (floats, inverse, classification, kind).
  bool sameState(const Matrix& other) const;

 private:
  void postMultiply(const float rhs[16], std::uint32_t rhsFlags);
  void classifyFromFloats();
  void classifyFromFlags();
  void recomputeInverse();
  bool geometryWithin(std::uint32_t allowed) const;

  float m_[16];
  float inv_[16];
  std::uint32_t flags_ = 0;
  Kind kind_ = Kind::Identity;
};

// The normal rescale factor of update_modelview_scale (light.c): 1 when the
// modelview is length preserving; otherwise f = inv[2]^2 + inv[6]^2 + inv[10]^2
// (1 if below 1e-12) and the result is 1/sqrtf(f) for eye-space lighting,
// sqrtf(f) for object-space lighting. Analyses mv first if it is stale (the
// reference always has it analysed at that point).
float modelviewInverseScale(Matrix& mv, bool eyeSpace);

}  // namespace fgl
