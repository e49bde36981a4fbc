// Matrix arithmetic, classification and inversion with the reference's exact
// float operation order (Mesa 22.3.6 src/mesa/math/m_matrix.c and
// util_invert_mat4x4 in src/util/u_math.c). Every sum is evaluated left to
// right and nothing may be fused (the project builds with -ffp-contract=off).
#include "transform/matrix.hpp"

#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

namespace fgl {
namespace {

constexpr float kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// Bits that describe what went into the matrix (as opposed to stale markers).
constexpr std::uint32_t kGeometryBits = Matrix::kProjective | Matrix::kRotation | Matrix::kTranslation |
                                        Matrix::kUniformScale | Matrix::kGeneralScale | Matrix::kGeneral3D |
                                        Matrix::kPerspective | Matrix::kSingular;
constexpr std::uint32_t kAffineBits = Matrix::kRotation | Matrix::kTranslation | Matrix::kUniformScale |
                                      Matrix::kGeneralScale | Matrix::kGeneral3D;
constexpr std::uint32_t kAnglePreservingBits = Matrix::kRotation | Matrix::kTranslation | Matrix::kUniformScale;
constexpr std::uint32_t kLengthPreservingBits = Matrix::kRotation | Matrix::kTranslation;
constexpr std::uint32_t kStaleBits = Matrix::kStaleKind | Matrix::kStaleFlags | Matrix::kStaleInverse;

// Tolerance of the from-scratch classification, compared squared as the reference does.
constexpr float kClassifyTolerance = 1e-6F;
constexpr float kClassifyToleranceSq = kClassifyTolerance * kClassifyTolerance;

inline float& at(float* m, int row, int col) { return m[col * 4 + row]; }
inline float at(const float* m, int row, int col) { return m[col * 4 + row]; }

inline float squared(float v) { return v * v; }

bool geometryWithinMask(std::uint32_t flags, std::uint32_t allowed) {
  return (flags & kGeometryBits & ~allowed) == 0;
}

// Full product, each entry ((a0*b0 + a1*b1) + a2*b2) + a3*b3. out may alias a.
void multiplyGeneral(float* out, const float* a, const float* b) {
  float result[16];
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      at(result, row, col) = at(a, row, 0) * at(b, 0, col) + at(a, row, 1) * at(b, 1, col) +
                             at(a, row, 2) * at(b, 2, col) + at(a, row, 3) * at(b, 3, col);
    }
  }
  std::memcpy(out, result, sizeof(result));
}

// Product of two matrices assumed affine: the bottom row of b is taken as
// (0,0,0,1) and the result's bottom row is set to it, so terms against those
// entries are omitted (which can differ from the full product in zero signs).
void multiplyAffine(float* out, const float* a, const float* b) {
  float result[16];
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      at(result, row, col) = at(a, row, 0) * at(b, 0, col) + at(a, row, 1) * at(b, 1, col) +
                             at(a, row, 2) * at(b, 2, col);
    }
    at(result, row, 3) =
        at(a, row, 0) * at(b, 0, 3) + at(a, row, 1) * at(b, 1, 3) + at(a, row, 2) * at(b, 2, 3) + at(a, row, 3);
  }
  at(result, 3, 0) = 0;
  at(result, 3, 1) = 0;
  at(result, 3, 2) = 0;
  at(result, 3, 3) = 1;
  std::memcpy(out, result, sizeof(result));
}

// ---- Inverse routines. Each returns false for a singular matrix before
// writing anything; the affine ones never touch row 3 of `out`.

// Gauss-Jordan elimination with partial pivoting on the augmented rows
// [M | I] (util_invert_mat4x4). Pivot rows are found by one bubble pass from
// the bottom, the identity half skips updates against zero pivot-row entries
// during the first two eliminations, and back substitution multiplies by the
// reciprocal of the pivot.
bool invertGaussJordan(const float* in, float* out) {
  float storage[4][8];
  float* rows[4] = {storage[0], storage[1], storage[2], storage[3]};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      rows[r][c] = at(in, r, c);
      rows[r][4 + c] = (r == c) ? 1.0F : 0.0F;
    }
  }

  for (int pivot = 0; pivot < 3; ++pivot) {
    for (int r = 3; r > pivot; --r) {
      if (std::fabs(rows[r][pivot]) > std::fabs(rows[r - 1][pivot])) std::swap(rows[r], rows[r - 1]);
    }
    if (rows[pivot][pivot] == 0.0F) return false;

    float factor[4] = {};
    for (int r = pivot + 1; r < 4; ++r) factor[r] = rows[r][pivot] / rows[pivot][pivot];

    const bool skipZeroAugmented = pivot < 2;
    for (int c = pivot + 1; c < 8; ++c) {
      const float pivotEntry = rows[pivot][c];
      if (skipZeroAugmented && c >= 4 && pivotEntry == 0.0F) continue;
      for (int r = pivot + 1; r < 4; ++r) rows[r][c] -= factor[r] * pivotEntry;
    }
  }
  if (rows[3][3] == 0.0F) return false;

  const float lastReciprocal = 1.0F / rows[3][3];
  for (int c = 4; c < 8; ++c) rows[3][c] *= lastReciprocal;

  // Row `done` is final; fold it into the rows above. The row directly above
  // is finalised in the same step (scaled by its pivot reciprocal).
  for (int done = 3; done > 0; --done) {
    for (int r = done - 1; r >= 0; --r) {
      const float coefficient = rows[r][done];
      if (r == done - 1) {
        const float reciprocal = 1.0F / rows[r][r];
        for (int c = 4; c < 8; ++c) rows[r][c] = reciprocal * (rows[r][c] - rows[done][c] * coefficient);
      } else {
        for (int c = 4; c < 8; ++c) rows[r][c] -= rows[done][c] * coefficient;
      }
    }
  }

  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) at(out, r, c) = rows[r][4 + c];
  }
  return true;
}

// Inverse translation column: t' = -(R' * t), R' the already inverted 3x3.
void invertTranslationColumn(const float* in, float* out) {
  for (int r = 0; r < 3; ++r) {
    at(out, r, 3) = -(at(in, 0, 3) * at(out, r, 0) + at(in, 1, 3) * at(out, r, 1) + at(in, 2, 3) * at(out, r, 2));
  }
}

// Affine matrix with an arbitrary 3x3: adjugate over the determinant. The six
// determinant terms are accumulated separately by sign before being combined.
bool invertAffineGeneral(const float* in, float* out) {
  const float terms[6] = {
      at(in, 0, 0) * at(in, 1, 1) * at(in, 2, 2),  at(in, 1, 0) * at(in, 2, 1) * at(in, 0, 2),
      at(in, 2, 0) * at(in, 0, 1) * at(in, 1, 2),  -at(in, 2, 0) * at(in, 1, 1) * at(in, 0, 2),
      -at(in, 1, 0) * at(in, 0, 1) * at(in, 2, 2), -at(in, 0, 0) * at(in, 2, 1) * at(in, 1, 2),
  };
  float positiveSum = 0.0F;
  float negativeSum = 0.0F;
  for (float t : terms) {
    if (t >= 0.0F)
      positiveSum += t;
    else
      negativeSum += t;  // NaN lands here too
  }
  float det = positiveSum + negativeSum;
  if (std::fabs(det) < 1e-25F) return false;
  det = 1.0F / det;

  // Cofactor (r,c) of the transpose, in the reference's operand order.
  at(out, 0, 0) = (at(in, 1, 1) * at(in, 2, 2) - at(in, 2, 1) * at(in, 1, 2)) * det;
  at(out, 0, 1) = -(at(in, 0, 1) * at(in, 2, 2) - at(in, 2, 1) * at(in, 0, 2)) * det;
  at(out, 0, 2) = (at(in, 0, 1) * at(in, 1, 2) - at(in, 1, 1) * at(in, 0, 2)) * det;
  at(out, 1, 0) = -(at(in, 1, 0) * at(in, 2, 2) - at(in, 2, 0) * at(in, 1, 2)) * det;
  at(out, 1, 1) = (at(in, 0, 0) * at(in, 2, 2) - at(in, 2, 0) * at(in, 0, 2)) * det;
  at(out, 1, 2) = -(at(in, 0, 0) * at(in, 1, 2) - at(in, 1, 0) * at(in, 0, 2)) * det;
  at(out, 2, 0) = (at(in, 1, 0) * at(in, 2, 1) - at(in, 2, 0) * at(in, 1, 1)) * det;
  at(out, 2, 1) = -(at(in, 0, 0) * at(in, 2, 1) - at(in, 2, 0) * at(in, 0, 1)) * det;
  at(out, 2, 2) = (at(in, 0, 0) * at(in, 1, 1) - at(in, 1, 0) * at(in, 0, 1)) * det;

  invertTranslationColumn(in, out);
  return true;
}

// Affine matrix: rotation / uniformly scaled rotation / pure translation get
// the transpose shortcut (trusting the classification bits), anything else
// the general adjugate.
bool invertAffine(const float* in, std::uint32_t flags, float* out) {
  if (!geometryWithinMask(flags, kAnglePreservingBits)) return invertAffineGeneral(in, out);

  if (flags & Matrix::kUniformScale) {
    // Squared scale taken from the first row.
    float scaleSq = at(in, 0, 0) * at(in, 0, 0) + at(in, 0, 1) * at(in, 0, 1) + at(in, 0, 2) * at(in, 0, 2);
    if (scaleSq == 0.0F) return false;
    scaleSq = 1.0F / scaleSq;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) at(out, r, c) = scaleSq * at(in, c, r);
    }
  } else if (flags & Matrix::kRotation) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) at(out, r, c) = at(in, c, r);
    }
  } else {
    std::memcpy(out, kIdentity, sizeof(kIdentity));
    for (int r = 0; r < 3; ++r) at(out, r, 3) = -at(in, r, 3);
    return true;
  }

  if (flags & Matrix::kTranslation) {
    invertTranslationColumn(in, out);
  } else {
    for (int r = 0; r < 3; ++r) at(out, r, 3) = 0.0F;
  }
  return true;
}

// Diagonal scale plus translation, over the first `axes` axes (2 or 3).
bool invertDiagonal(const float* in, std::uint32_t flags, int axes, float* out) {
  for (int i = 0; i < axes; ++i) {
    if (at(in, i, i) == 0) return false;
  }
  std::memcpy(out, kIdentity, sizeof(kIdentity));
  for (int i = 0; i < axes; ++i) at(out, i, i) = 1.0F / at(in, i, i);
  if (flags & Matrix::kTranslation) {
    for (int i = 0; i < axes; ++i) at(out, i, 3) = -(at(in, i, 3) * at(out, i, i));
  }
  return true;
}

// Entry patterns for the from-scratch classification, written row by row
// (row 0 = m[0] m[4] m[8] m[12]): '0' exactly zero (either sign), '1' exactly
// one, '-' exactly minus one, '.' anything.
struct EntryPattern {
  const char* rows;
  bool matches(const float* m) const {
    for (int row = 0; row < 4; ++row) {
      for (int col = 0; col < 4; ++col) {
        const float v = at(m, row, col);
        switch (rows[row * 4 + col]) {
          case '0': if (!(v == 0.0F)) return false; break;
          case '1': if (!(v == 1.0F)) return false; break;
          case '-': if (!(v == -1.0F)) return false; break;
          default: break;
        }
      }
    }
    return true;
  }
};

constexpr EntryPattern kIdentityPattern{"1000" "0100" "0010" "0001"};
constexpr EntryPattern kNoRotation2DPattern{".00." "0.0." "0010" "0001"};
constexpr EntryPattern kAffine2DPattern{"..0." "..0." "0010" "0001"};
constexpr EntryPattern kNoRotation3DPattern{".00." "0.0." "00.." "0001"};
constexpr EntryPattern kAffine3DPattern{"...." "...." "...." "0001"};
constexpr EntryPattern kPerspectivePattern{".0.0" "0..0" "00.." "00-0"};

float dot2(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1]; }
float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

Matrix::Matrix() {
  std::memcpy(m_, kIdentity, sizeof(m_));
  std::memcpy(inv_, kIdentity, sizeof(inv_));
}

bool Matrix::geometryWithin(std::uint32_t allowed) const { return geometryWithinMask(flags_, allowed); }

bool Matrix::isLengthPreserving() const { return geometryWithin(kLengthPreservingBits); }
bool Matrix::hasRotation() const { return (flags_ & (kProjective | kRotation | kGeneral3D | kPerspective)) != 0; }
bool Matrix::isGeneralScale() const { return (flags_ & kGeneralScale) != 0; }
bool Matrix::isDirty() const { return (flags_ & kStaleBits) != 0; }

const float* Matrix::inverse() {
  analyse();
  return inv_;
}

void Matrix::analyse() {
  if (flags_ & kStaleKind) {
    if (flags_ & kStaleFlags)
      classifyFromFloats();
    else
      classifyFromFlags();
  }
  if (flags_ & kStaleInverse) {
    recomputeInverse();
    flags_ &= ~kStaleInverse;
  }
  flags_ &= ~(kStaleFlags | kStaleKind);
}

void Matrix::classifyFromFloats() {
  const float* m = m_;
  flags_ &= ~kGeometryBits;
  if (!(m[12] == 0.0F && m[13] == 0.0F && m[14] == 0.0F)) flags_ |= kTranslation;

  if (kIdentityPattern.matches(m)) {
    kind_ = Kind::Identity;
  } else if (kNoRotation2DPattern.matches(m)) {
    kind_ = Kind::NoRotation2D;
    if (!(m[0] == 1.0F && m[5] == 1.0F)) flags_ |= kGeneralScale;
  } else if (kAffine2DPattern.matches(m)) {
    kind_ = Kind::Affine2D;
    const float col0Sq = dot2(m, m);
    const float col1Sq = dot2(m + 4, m + 4);
    const float col01 = dot2(m, m + 4);
    if (squared(col0Sq - 1) > kClassifyToleranceSq || squared(col1Sq - 1) > kClassifyToleranceSq)
      flags_ |= kGeneralScale;
    flags_ |= (squared(col01) > kClassifyToleranceSq) ? kGeneral3D : kRotation;
  } else if (kNoRotation3DPattern.matches(m)) {
    kind_ = Kind::NoRotation3D;
    if (squared(m[0] - m[5]) < kClassifyToleranceSq && squared(m[0] - m[10]) < kClassifyToleranceSq) {
      if (squared(m[0] - 1.0F) > kClassifyToleranceSq) flags_ |= kUniformScale;
    } else {
      flags_ |= kGeneralScale;
    }
  } else if (kAffine3DPattern.matches(m)) {
    kind_ = Kind::Affine3D;
    const float col0Sq = dot3(m, m);
    const float col1Sq = dot3(m + 4, m + 4);
    const float col2Sq = dot3(m + 8, m + 8);
    const float col01 = dot3(m, m + 4);
    if (squared(col0Sq - col1Sq) < kClassifyToleranceSq && squared(col0Sq - col2Sq) < kClassifyToleranceSq) {
      if (squared(col0Sq - 1.0F) > kClassifyToleranceSq) flags_ |= kUniformScale;
    } else {
      flags_ |= kGeneralScale;
    }
    // A rotation has orthogonal first columns whose cross product is the third.
    bool rotation = false;
    if (squared(col01) < kClassifyToleranceSq) {
      const float crossMinusCol2[3] = {
          (m[1] * m[6] - m[2] * m[5]) - m[8],
          (m[2] * m[4] - m[0] * m[6]) - m[9],
          (m[0] * m[5] - m[1] * m[4]) - m[10],
      };
      rotation = dot3(crossMinusCol2, crossMinusCol2) < kClassifyToleranceSq;
    }
    flags_ |= rotation ? kRotation : kGeneral3D;
  } else if (kPerspectivePattern.matches(m)) {
    kind_ = Kind::Perspective;
    flags_ |= kProjective;
  } else {
    kind_ = Kind::General;
    flags_ |= kProjective;
  }
}

void Matrix::classifyFromFlags() {
  const float* m = m_;
  if (geometryWithin(0)) {
    kind_ = Kind::Identity;
  } else if (geometryWithin(kTranslation | kUniformScale | kGeneralScale)) {
    kind_ = (m[10] == 1.0F && m[14] == 0.0F) ? Kind::NoRotation2D : Kind::NoRotation3D;
  } else if (geometryWithin(kAffineBits)) {
    const bool planar = m[8] == 0.0F && m[9] == 0.0F && m[2] == 0.0F && m[6] == 0.0F && m[10] == 1.0F && m[14] == 0.0F;
    kind_ = planar ? Kind::Affine2D : Kind::Affine3D;
  } else if (m[4] == 0.0F && m[12] == 0.0F && m[1] == 0.0F && m[13] == 0.0F && m[2] == 0.0F && m[6] == 0.0F &&
             m[3] == 0.0F && m[7] == 0.0F && m[11] == -1.0F && m[15] == 0.0F) {
    kind_ = Kind::Perspective;
  } else {
    kind_ = Kind::General;
  }
}

void Matrix::recomputeInverse() {
  bool ok = false;
  switch (kind_) {
    case Kind::Identity:
      std::memcpy(inv_, kIdentity, sizeof(inv_));
      ok = true;
      break;
    case Kind::NoRotation3D: ok = invertDiagonal(m_, flags_, 3, inv_); break;
    case Kind::NoRotation2D: ok = invertDiagonal(m_, flags_, 2, inv_); break;
    case Kind::Affine2D:
    case Kind::Affine3D: ok = invertAffine(m_, flags_, inv_); break;
    case Kind::General:
    case Kind::Perspective: ok = invertGaussJordan(m_, inv_); break;
  }
  if (ok) {
    flags_ &= ~kSingular;
  } else {
    flags_ |= kSingular;
    std::memcpy(inv_, kIdentity, sizeof(inv_));
  }
}

void Matrix::setIdentity() {
  std::memcpy(m_, kIdentity, sizeof(m_));
  std::memcpy(inv_, kIdentity, sizeof(inv_));
  kind_ = Kind::Identity;
  flags_ &= ~kStaleBits;  // geometry bits are deliberately kept, as the reference does
}

void Matrix::load(const float m[16]) {
  if (std::memcmp(m, m_, sizeof(m_)) == 0) return;
  std::memcpy(m_, m, sizeof(m_));
  flags_ = kProjective | kStaleBits;
}

void Matrix::multiply(const float m[16]) {
  if (std::memcmp(m, kIdentity, sizeof(kIdentity)) == 0) return;
  flags_ |= kProjective | kStaleBits;
  multiplyGeneral(m_, m_, m);
}

void Matrix::postMultiply(const float rhs[16], std::uint32_t rhsFlags) {
  flags_ |= rhsFlags | kStaleKind | kStaleInverse;
  if (geometryWithin(kAffineBits))
    multiplyAffine(m_, m_, rhs);
  else
    multiplyGeneral(m_, m_, rhs);
}

Matrix Matrix::product(const Matrix& a, const Matrix& b) {
  Matrix result;
  result.flags_ = a.flags_ | b.flags_ | kStaleKind | kStaleInverse;
  if (result.geometryWithin(kAffineBits))
    multiplyAffine(result.m_, a.m_, b.m_);
  else
    multiplyGeneral(result.m_, a.m_, b.m_);
  return result;
}

void Matrix::translate(float x, float y, float z) {
  for (int r = 0; r < 4; ++r) m_[12 + r] = m_[r] * x + m_[4 + r] * y + m_[8 + r] * z + m_[12 + r];
  flags_ |= kTranslation | kStaleKind | kStaleInverse;
}

void Matrix::scale(float x, float y, float z) {
  for (int r = 0; r < 4; ++r) {
    m_[r] *= x;
    m_[4 + r] *= y;
    m_[8 + r] *= z;
  }
  const bool uniform = std::fabs(x - y) < 1e-8F && std::fabs(x - z) < 1e-8F;
  flags_ |= (uniform ? kUniformScale : kGeneralScale) | kStaleKind | kStaleInverse;
}

void Matrix::rotate(float angleDeg, float x, float y, float z) {
  if (angleDeg == 0.0F) return;  // glRotate's own early-out

  // The angle is converted to radians in double, then rounded to float.
  const float radians = static_cast<float>(static_cast<double>(angleDeg) * std::numbers::pi / 180.0);
  const float s = std::sin(radians);
  const float c = std::cos(radians);

  float rot[16];
  std::memcpy(rot, kIdentity, sizeof(rot));

  // Rotations about a coordinate axis (the other two components exactly zero)
  // use the exact c / +-s pattern; the sign of the axis picks the direction.
  auto setPlane = [&](int i, int j, bool negativeAxis) {
    at(rot, i, i) = c;
    at(rot, j, j) = c;
    at(rot, i, j) = negativeAxis ? s : -s;
    at(rot, j, i) = negativeAxis ? -s : s;
  };
  const bool xZero = x == 0.0F, yZero = y == 0.0F, zZero = z == 0.0F;
  if (xZero && yZero && !zZero) {
    setPlane(0, 1, z < 0.0F);
  } else if (xZero && zZero && !yZero) {
    setPlane(2, 0, y < 0.0F);
  } else if (yZero && zZero && !xZero) {
    setPlane(1, 2, x < 0.0F);
  } else {
    const float length = std::sqrt(x * x + y * y + z * z);
    if (length <= 1.0e-4F) return;  // degenerate axis: matrix untouched
    x /= length;
    y /= length;
    z /= length;
    const float xx = x * x, yy = y * y, zz = z * z;
    const float xy = x * y, yz = y * z, zx = z * x;
    const float xs = x * s, ys = y * s, zs = z * s;
    const float oneMinusC = 1.0F - c;
    at(rot, 0, 0) = (oneMinusC * xx) + c;
    at(rot, 0, 1) = (oneMinusC * xy) - zs;
    at(rot, 0, 2) = (oneMinusC * zx) + ys;
    at(rot, 1, 0) = (oneMinusC * xy) + zs;
    at(rot, 1, 1) = (oneMinusC * yy) + c;
    at(rot, 1, 2) = (oneMinusC * yz) - xs;
    at(rot, 2, 0) = (oneMinusC * zx) - ys;
    at(rot, 2, 1) = (oneMinusC * yz) + xs;
    at(rot, 2, 2) = (oneMinusC * zz) + c;
  }
  postMultiply(rot, kRotation);
}

void Matrix::frustum(float l, float r, float b, float t, float n, float f) {
  float proj[16] = {};
  at(proj, 0, 0) = (2.0F * n) / (r - l);
  at(proj, 1, 1) = (2.0F * n) / (t - b);
  at(proj, 0, 2) = (r + l) / (r - l);
  at(proj, 1, 2) = (t + b) / (t - b);
  at(proj, 2, 2) = -(f + n) / (f - n);
  at(proj, 2, 3) = -(2.0F * f * n) / (f - n);
  at(proj, 3, 2) = -1.0F;
  postMultiply(proj, kPerspective);
}

void Matrix::ortho(float l, float r, float b, float t, float n, float f) {
  float proj[16] = {};
  at(proj, 0, 0) = 2.0F / (r - l);
  at(proj, 0, 3) = -(r + l) / (r - l);
  at(proj, 1, 1) = 2.0F / (t - b);
  at(proj, 1, 3) = -(t + b) / (t - b);
  at(proj, 2, 2) = -2.0F / (f - n);
  at(proj, 2, 3) = -(f + n) / (f - n);
  at(proj, 3, 3) = 1.0F;
  postMultiply(proj, kGeneralScale | kTranslation);
}

void Matrix::transformPoint(const float* m16, const float in[4], float out[4]) {
  const float p0 = in[0], p1 = in[1], p2 = in[2], p3 = in[3];  // in may alias out
  for (int i = 0; i < 4; ++i) out[i] = m16[i] * p0 + m16[4 + i] * p1 + m16[8 + i] * p2 + m16[12 + i] * p3;
}

void Matrix::transformDirection(const float* m16, const float in[3], float out[3]) {
  const float d0 = in[0], d1 = in[1], d2 = in[2];
  for (int i = 0; i < 3; ++i) out[i] = d0 * m16[i] + d1 * m16[4 + i] + d2 * m16[8 + i];
}

void Matrix::transformNormal(const float in[3], const float* m16, float out[3]) {
  const float n0 = in[0], n1 = in[1], n2 = in[2];
  for (int j = 0; j < 3; ++j) out[j] = n0 * m16[4 * j] + n1 * m16[4 * j + 1] + n2 * m16[4 * j + 2];
}

bool Matrix::operator==(const Matrix& other) const { return std::memcmp(m_, other.m_, sizeof(m_)) == 0; }

bool Matrix::sameState(const Matrix& other) const {
  return std::memcmp(m_, other.m_, sizeof(m_)) == 0 && std::memcmp(inv_, other.inv_, sizeof(inv_)) == 0 &&
         flags_ == other.flags_ && kind_ == other.kind_;
}

float modelviewInverseScale(Matrix& mv, bool eyeSpace) {
  if (mv.isDirty()) mv.analyse();
  if (mv.isLengthPreserving()) return 1.0F;
  const float* inv = mv.storedInverse();
  float f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
  if (f < 1e-12F) f = 1.0F;
  return eyeSpace ? 1.0F / std::sqrt(f) : std::sqrt(f);
}

}  // namespace fgl
