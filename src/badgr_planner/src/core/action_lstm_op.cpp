// badgr::action_lstm (see badgr_planner/ops.hpp): the planning model's per-sequence part in one operator.
//
// Why: at N 4096 the ATen form of the recurrence (one GEMM per step, then sigmoid, mul, addcmul, ...)
// makes ~6 passes per step over [N, 4U] and [N, U] tensors of 1-4 MB, out of the cache, and ~170 small
// parallel ops per forward. Here each thread takes a group of 12 sequences at a time and runs all H steps
// of it: action MLP, gate product, gate elementwise work, head MLP, with every intermediate in a few KB of
// scratch in its L1 cache; only x and y touch memory. The products are register-blocked (6 rows x 16
// columns of FMA accumulators over weights packed once per call, the gates' scale factors folded in); the
// gates' sigmoids use a vectorised 2^x (degree-6 polynomial, ~1e-7 relative) and a Newton-refined
// reciprocal in the AVX2+FMA kernels, std::exp2 and std::tanh in the scalar fallback for CPUs without
// AVX2/FMA (chosen at run time).
#include "badgr_planner/ops.hpp"

#include <ATen/Parallel.h>
#include <ATen/core/Tensor.h>
#include <ATen/ops/empty.h>
#include <c10/util/Exception.h>
#include <torch/library.h>

#include <omp.h>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace badgr_planner {
namespace ops {
namespace {

constexpr int kNr = 16;    // columns per weight tile (two 8-float vectors)
constexpr int kMr = 6;     // rows per register block: 6 x 16 accumulators = 12 of the 16 ymm registers
constexpr int kPanels = 2;  // register blocks per group: a weight tile loaded from L2 serves 12 rows

int tilesFor(int64_t n) {
  return static_cast<int>((n + kNr - 1) / kNr);
}

/// A Linear's weight W [out, in] as B = W^T in column tiles: b[tile][in][16] (zero past `out`), and its
/// bias padded to tiles * 16.
struct Packed {
  int in = 0, out = 0, tiles = 0;
  std::vector<float> b, bias;
  const float* tile(int j) const { return b.data() + static_cast<size_t>(j) * in * kNr; }
};

/// w: [out, in] row-major; bias0/bias1 (either may be null): added.
Packed pack(const float* w, int out, int in, const float* bias0, const float* bias1) {
  Packed p;
  p.in = in;
  p.out = out;
  p.tiles = tilesFor(out);
  p.b.assign(static_cast<size_t>(p.tiles) * in * kNr, 0.0f);
  p.bias.assign(static_cast<size_t>(p.tiles) * kNr, 0.0f);
  for (int n = 0; n < out; ++n) {
    float* dst = p.b.data() + static_cast<size_t>(n / kNr) * in * kNr + n % kNr;
    for (int k = 0; k < in; ++k) dst[static_cast<size_t>(k) * kNr] = w[static_cast<size_t>(n) * in + k];
    p.bias[n] = (bias0 ? bias0[n] : 0.0f) + (bias1 ? bias1[n] : 0.0f);
  }
  return p;
}

// ---- kernels ----------------------------------------------------------------------------------------
// C[r][0..16) = bias + sum_k A[r][k] B[k][0..16) for r < MR (relu: max(., 0)).
using TileFn = void (*)(int K, const float* A, int lda, const float* B, const float* bias, float* C, int ldc);
// One LSTM cell for `rows` rows: G [rows][4U] the gates' pre-activations i, f, g, o scaled by gateScale
// (the packed weights carry it): sigmoid(x) = 1 / (1 + 2^(-x log2 e)) and tanh(g) = 2 sigmoid(2g) - 1, so
// one pass of 1 / (1 + 2^G) over all of G (overwritten) gives i, f, o and (tanh(g) + 1) / 2; c [rows][U]
// in place, h out.
using CellFn = void (*)(int rows, int U, float* G, int ldg, float* c, int ldc, float* h, int ldh);

constexpr float kLog2e = 1.44269504088896341f;
/// The factor on gate q's (0..3: i, f, g, o) weights and bias.
float gateScale(int q) {
  return q == 2 ? -2.0f * kLog2e : -kLog2e;
}

template <int MR, bool RELU>
void tileScalar(int K, const float* A, int lda, const float* B, const float* bias, float* C, int ldc) {
  for (int r = 0; r < MR; ++r) {
    float acc[kNr];
    for (int j = 0; j < kNr; ++j) acc[j] = bias[j];
    const float* a = A + static_cast<size_t>(r) * lda;
    for (int k = 0; k < K; ++k) {
      const float ak = a[k];
      const float* b = B + static_cast<size_t>(k) * kNr;
      for (int j = 0; j < kNr; ++j) acc[j] += ak * b[j];
    }
    float* c = C + static_cast<size_t>(r) * ldc;
    for (int j = 0; j < kNr; ++j) c[j] = RELU ? std::max(acc[j], 0.0f) : acc[j];
  }
}

/// 1 / (1 + 2^t): sigmoid(x) for t = -x log2 e.
float sigmoid2Scalar(float t) {
  return 1.0f / (1.0f + std::exp2(t));
}

void cellScalar(int rows, int U, float* G, int ldg, float* c, int ldc, float* h, int ldh) {
  for (int r = 0; r < rows; ++r) {
    const float* g = G + static_cast<size_t>(r) * ldg;
    float* cr = c + static_cast<size_t>(r) * ldc;
    float* hr = h + static_cast<size_t>(r) * ldh;
    for (int j = 0; j < U; ++j) {
      const float i = sigmoid2Scalar(g[j]), f = sigmoid2Scalar(g[U + j]),
                  gg = 2.0f * sigmoid2Scalar(g[2 * U + j]) - 1.0f, o = sigmoid2Scalar(g[3 * U + j]);
      cr[j] = f * cr[j] + i * gg;
      hr[j] = o * std::tanh(cr[j]);
    }
  }
}

#if defined(__x86_64__) || defined(__i386__)
#define BADGR_AVX2 __attribute__((target("avx2,fma")))

template <int MR, bool RELU>
BADGR_AVX2 void tileAvx2(int K, const float* A, int lda, const float* B, const float* bias, float* C,
                         int ldc) {
  __m256 acc0[MR], acc1[MR];
  const __m256 bias0 = _mm256_loadu_ps(bias), bias1 = _mm256_loadu_ps(bias + 8);
#pragma GCC unroll 6
  for (int r = 0; r < MR; ++r) {
    acc0[r] = bias0;
    acc1[r] = bias1;
  }
  for (int k = 0; k < K; ++k) {
    const __m256 b0 = _mm256_loadu_ps(B + static_cast<size_t>(k) * kNr);
    const __m256 b1 = _mm256_loadu_ps(B + static_cast<size_t>(k) * kNr + 8);
#pragma GCC unroll 6
    for (int r = 0; r < MR; ++r) {
      const __m256 a = _mm256_broadcast_ss(A + static_cast<size_t>(r) * lda + k);
      acc0[r] = _mm256_fmadd_ps(a, b0, acc0[r]);
      acc1[r] = _mm256_fmadd_ps(a, b1, acc1[r]);
    }
  }
  const __m256 zero = _mm256_setzero_ps();  // max(0, NaN) is the second operand: NaN, as ATen's relu
#pragma GCC unroll 6
  for (int r = 0; r < MR; ++r) {
    float* c = C + static_cast<size_t>(r) * ldc;
    _mm256_storeu_ps(c, RELU ? _mm256_max_ps(zero, acc0[r]) : acc0[r]);
    _mm256_storeu_ps(c + 8, RELU ? _mm256_max_ps(zero, acc1[r]) : acc1[r]);
  }
}

// 2^t, t clamped to [-126, 126] (NaN kept): t = n + r, n = round(t) by the shifter trick, |r| <= 1/2
// (exact), 2^r by a degree-6 near-minimax polynomial (9.6e-8 relative in float, fitted here), times 2^n
// made in the exponent bits of the shifted n.
BADGR_AVX2 inline __m256 exp2Avx2(__m256 t) {
  t = _mm256_min_ps(_mm256_set1_ps(126.0f), _mm256_max_ps(_mm256_set1_ps(-126.0f), t));
  const __m256 shifter = _mm256_set1_ps(12582912.0f + 127.0f);  // 1.5 * 2^23 + the exponent bias
  const __m256 nb = _mm256_add_ps(t, shifter);                   // round(t) + 127 in its low mantissa bits
  const __m256 r = _mm256_sub_ps(t, _mm256_sub_ps(nb, shifter));
  __m256 p = _mm256_set1_ps(0.0001534581242594868f);
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.0013399930903688073f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.009618489071726799f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.05550328642129898f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.24022646248340607f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(0.6931471824645996f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.0f));
  return _mm256_mul_ps(p, _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_castps_si256(nb), 23)));
}

// 1 / d for d >= 1: the reciprocal estimate (12 bits) and one Newton step, ~1e-7 relative; vdivps costs
// several times more here, on 5 of every 4 U gate values per step.
BADGR_AVX2 inline __m256 reciprocalAvx2(__m256 d) {
  const __m256 r = _mm256_rcp_ps(d);
  return _mm256_fmadd_ps(r, _mm256_fnmadd_ps(d, r, _mm256_set1_ps(1.0f)), r);
}

/// 1 / (1 + 2^t): sigmoid(x) for t = -x log2 e.
BADGR_AVX2 inline __m256 sigmoid2Avx2(__m256 t) {
  return reciprocalAvx2(_mm256_add_ps(_mm256_set1_ps(1.0f), exp2Avx2(t)));
}

BADGR_AVX2 void cellAvx2(int rows, int U, float* G, int ldg, float* c, int ldc, float* h, int ldh) {
  // First every gate value through the sigmoid: one short chain per vector, all independent, so that the
  // out-of-order core overlaps them (a loop doing i, f, g, o, c and h per vector is bound by its latency).
  const int width = 4 * U, vec = width / 8 * 8;
  for (int r = 0; r < rows; ++r) {
    float* g = G + static_cast<size_t>(r) * ldg;
#pragma GCC unroll 4
    for (int j = 0; j < vec; j += 8) _mm256_storeu_ps(g + j, sigmoid2Avx2(_mm256_loadu_ps(g + j)));
    for (int j = vec; j < width; ++j) g[j] = sigmoid2Scalar(g[j]);
  }
  const __m256 one = _mm256_set1_ps(1.0f), two = _mm256_set1_ps(2.0f);
  const __m256 c_scale = _mm256_set1_ps(-2.0f * kLog2e);  // tanh(c) = 2 sigmoid(2c) - 1
  const int uvec = U / 8 * 8;
  for (int r = 0; r < rows; ++r) {
    const float* g = G + static_cast<size_t>(r) * ldg;
    float* cr = c + static_cast<size_t>(r) * ldc;
    float* hr = h + static_cast<size_t>(r) * ldh;
    for (int j = 0; j < uvec; j += 8) {
      const __m256 gg = _mm256_fmsub_ps(two, _mm256_loadu_ps(g + 2 * U + j), one);  // tanh(g)
      const __m256 cn = _mm256_fmadd_ps(_mm256_loadu_ps(g + U + j), _mm256_loadu_ps(cr + j),
                                        _mm256_mul_ps(_mm256_loadu_ps(g + j), gg));
      _mm256_storeu_ps(cr + j, cn);
      const __m256 tc = _mm256_fmsub_ps(two, sigmoid2Avx2(_mm256_mul_ps(cn, c_scale)), one);  // tanh(c)
      _mm256_storeu_ps(hr + j, _mm256_mul_ps(_mm256_loadu_ps(g + 3 * U + j), tc));
    }
    for (int j = uvec; j < U; ++j) {
      cr[j] = g[U + j] * cr[j] + g[j] * (2.0f * g[2 * U + j] - 1.0f);
      hr[j] = g[3 * U + j] * std::tanh(cr[j]);
    }
  }
}

bool haveAvx2Fma() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#endif  // x86: elsewhere the scalar kernels only

struct Kernels {
  TileFn tile[2][kMr + 1] = {};  // [relu][rows]
  CellFn cell = nullptr;
  const char* name = "";
};

#define BADGR_TILES(fn)                                                                            \
  {{nullptr, fn<1, false>, fn<2, false>, fn<3, false>, fn<4, false>, fn<5, false>, fn<6, false>}, \
   {nullptr, fn<1, true>, fn<2, true>, fn<3, true>, fn<4, true>, fn<5, true>, fn<6, true>}}

/// The AVX2+FMA kernels where the CPU has them, else the scalar ones; BADGR_ACTION_LSTM_KERNEL=scalar
/// (read once, at the first call) forces the scalar ones (tests).
const Kernels& kernels() {
  static const Kernels k = [] {
    static_assert(kMr == 6, "the tables below list rows 1..6");
    Kernels s{BADGR_TILES(tileScalar), cellScalar, "scalar"};
    const char* force = std::getenv("BADGR_ACTION_LSTM_KERNEL");
    if (force != nullptr && std::string(force) == "scalar") return s;
#if defined(__x86_64__) || defined(__i386__)
    if (haveAvx2Fma()) s = Kernels{BADGR_TILES(tileAvx2), cellAvx2, "avx2_fma"};
#endif
    return s;
  }();
  return k;
}
#undef BADGR_TILES

// ---- the operator -----------------------------------------------------------------------------------

std::atomic<int> g_threads{0};  // setActionLstmThreads

struct Model {
  int64_t N = 0, H = 0;
  int din = 0, U = 0, in = 0, out = 0;
  Packed in1, in2, gates, out1, out2;
  std::vector<float> c0, bias0;  // bias0: the step-0 gate bias, b + W_hh h0 (h0 is the same for every row)
  const float* x = nullptr;
  float* y = nullptr;
  // scratch row widths [floats]
  int ldz = 0, ldxh = 0, ldg = 0, ldy1 = 0, ldy2 = 0;
};

struct Scratch {
  std::vector<float> z, xh, g, c, y1, y2;
  explicit Scratch(const Model& m) {
    const size_t rows = kMr * kPanels;
    z.assign(rows * m.ldz, 0.0f);
    xh.assign(rows * m.ldxh, 0.0f);
    g.assign(rows * m.ldg, 0.0f);
    c.assign(rows * m.U, 0.0f);
    y1.assign(rows * m.ldy1, 0.0f);
    y2.assign(rows * m.ldy2, 0.0f);
  }
};

/// C[rows][w.tiles * 16] = A[rows][K] w (rows k_off .. k_off + K of its B) + bias (relu: max(0, .)),
/// tile by tile: a tile's weights stay in L1 for all the rows of the group.
void product(const Kernels& k, bool relu, int rows, const Packed& w, int K, int k_off, const float* bias,
             const float* A, int lda, float* C, int ldc) {
  for (int j = 0; j < w.tiles; ++j) {
    const float* b = w.tile(j) + static_cast<size_t>(k_off) * kNr;
    for (int r0 = 0; r0 < rows; r0 += kMr) {
      const TileFn tile = k.tile[relu ? 1 : 0][std::min(kMr, rows - r0)];
      tile(K, A + static_cast<size_t>(r0) * lda, lda, b, bias + j * kNr,
           C + static_cast<size_t>(r0) * ldc + j * kNr, ldc);
    }
  }
}

/// All H steps of sequences [n0, n0 + rows), rows <= kMr * kPanels.
void runGroup(const Model& m, const Kernels& k, int64_t n0, int rows, Scratch& s) {
  for (int r = 0; r < rows; ++r)
    std::copy(m.c0.begin(), m.c0.end(), s.c.begin() + static_cast<ptrdiff_t>(r) * m.U);
  float* xh = s.xh.data();  // row: [h | z | padding]
  for (int64_t t = 0; t < m.H; ++t) {
    // z_t = in2(relu(in1(x_t))) into xh[:, U:U+in]
    product(k, true, rows, m.in1, m.din, 0, m.in1.bias.data(), m.x + (n0 * m.H + t) * m.din,
            static_cast<int>(m.H) * m.din, s.z.data(), m.ldz);
    product(k, false, rows, m.in2, m.in2.in, 0, m.in2.bias.data(), s.z.data(), m.ldz, xh + m.U, m.ldxh);
    // gates = [h_(t-1) | z_t] [W_hh | W_ih]^T + b; step 0: h0 W_hh^T is in bias0, the product over z only
    if (t == 0)
      product(k, false, rows, m.gates, m.in, m.U, m.bias0.data(), xh + m.U, m.ldxh, s.g.data(), m.ldg);
    else
      product(k, false, rows, m.gates, m.U + m.in, 0, m.gates.bias.data(), xh, m.ldxh, s.g.data(), m.ldg);
    k.cell(rows, m.U, s.g.data(), m.ldg, s.c.data(), m.U, xh, m.ldxh);  // h_t into xh[:, 0:U]
    // y_t = out2(relu(out1(h_t)))
    product(k, true, rows, m.out1, m.U, 0, m.out1.bias.data(), xh, m.ldxh, s.y1.data(), m.ldy1);
    product(k, false, rows, m.out2, m.out2.in, 0, m.out2.bias.data(), s.y1.data(), m.ldy1, s.y2.data(),
            m.ldy2);
    for (int r = 0; r < rows; ++r)
      std::copy_n(s.y2.data() + static_cast<size_t>(r) * m.ldy2, m.out, m.y + ((n0 + r) * m.H + t) * m.out);
  }
}

/// t as a contiguous float32 tensor of `shape`: other floating types are converted (the operator computes
/// in fp32; under bf16 autocast the encoder hands it bf16 states), anything else refused.
at::Tensor floats(const at::Tensor& t, const char* what, std::initializer_list<int64_t> shape) {
  TORCH_CHECK(t.device().is_cpu(), "badgr::action_lstm: ", what, " must be a CPU tensor");
  TORCH_CHECK(at::isFloatingType(t.scalar_type()), "badgr::action_lstm: ", what,
              " must be a floating-point tensor, got ", t.scalar_type());
  TORCH_CHECK(t.sizes() == at::IntArrayRef(shape), "badgr::action_lstm: ", what, " has shape ", t.sizes(),
              ", expected ", at::IntArrayRef(shape));
  return t.scalar_type() == at::kFloat ? t.contiguous() : t.to(at::kFloat).contiguous();
}

at::Tensor actionLstm(const at::Tensor& x, const at::Tensor& in1_w, const at::Tensor& in1_b,
                      const at::Tensor& in2_w, const at::Tensor& in2_b, const at::Tensor& h0,
                      const at::Tensor& c0, const at::Tensor& w_ih, const at::Tensor& w_hh,
                      const at::Tensor& b_ih, const at::Tensor& b_hh, const at::Tensor& out1_w,
                      const at::Tensor& out1_b, const at::Tensor& out2_w, const at::Tensor& out2_b) {
  TORCH_CHECK(x.dim() == 3, "badgr::action_lstm: x must be [N, H, Din], got ", x.sizes());
  TORCH_CHECK(h0.dim() == 2 && c0.dim() == 2, "badgr::action_lstm: h0 and c0 must be [1, U], got ",
              h0.sizes(), " and ", c0.sizes());
  TORCH_CHECK(h0.size(0) == 1 && c0.size(0) == 1,
              "badgr::action_lstm: one initial state for all N sequences (the planning model encodes one "
              "image for all of them): h0 and c0 must be [1, U], got ",
              h0.sizes(), " and ", c0.sizes(), " (an image batch of ", h0.size(0), "?)");
  TORCH_CHECK(in1_w.dim() == 2 && in2_w.dim() == 2 && w_ih.dim() == 2 && out1_w.dim() == 2 &&
                  out2_w.dim() == 2,
              "badgr::action_lstm: weights must be 2-d [out, in]");
  Model m;
  m.N = x.size(0);
  m.H = x.size(1);
  m.din = static_cast<int>(x.size(2));
  m.U = static_cast<int>(h0.size(1));
  const int64_t d1 = in1_w.size(0), in = in2_w.size(0), g4 = 4 * static_cast<int64_t>(m.U);
  const int64_t m1 = out1_w.size(0), out = out2_w.size(0);
  m.in = static_cast<int>(in);
  m.out = static_cast<int>(out);
  const at::Tensor xc = floats(x, "x", {m.N, m.H, m.din});
  const at::Tensor in1w = floats(in1_w, "in1_w", {d1, m.din}), in1b = floats(in1_b, "in1_b", {d1});
  const at::Tensor in2w = floats(in2_w, "in2_w", {in, d1}), in2b = floats(in2_b, "in2_b", {in});
  const at::Tensor h0c = floats(h0, "h0", {1, m.U}), c0c = floats(c0, "c0", {1, m.U});
  const at::Tensor wih = floats(w_ih, "w_ih", {g4, in}), whh = floats(w_hh, "w_hh", {g4, m.U});
  const at::Tensor bih = floats(b_ih, "b_ih", {g4}), bhh = floats(b_hh, "b_hh", {g4});
  const at::Tensor o1w = floats(out1_w, "out1_w", {m1, m.U}), o1b = floats(out1_b, "out1_b", {m1});
  const at::Tensor o2w = floats(out2_w, "out2_w", {out, m1}), o2b = floats(out2_b, "out2_b", {out});
  at::Tensor y = at::empty({m.N, m.H, out}, x.options().dtype(at::kFloat));
  if (m.N == 0 || m.H == 0 || out == 0) return y;

  m.in1 = pack(in1w.data_ptr<float>(), static_cast<int>(d1), m.din, in1b.data_ptr<float>(), nullptr);
  m.in2 = pack(in2w.data_ptr<float>(), m.in, static_cast<int>(d1), in2b.data_ptr<float>(), nullptr);
  {
    // [W_hh | W_ih]: the gate product's A row is [h | z]; each gate's rows scaled, see CellFn
    const int K = m.U + m.in;
    std::vector<float> cat(static_cast<size_t>(g4) * K), bias(g4);
    const float* hh = whh.data_ptr<float>();
    const float* ih = wih.data_ptr<float>();
    for (int64_t n = 0; n < g4; ++n) {
      const float scale = gateScale(static_cast<int>(n / m.U));
      for (int k = 0; k < m.U; ++k) cat[n * K + k] = scale * hh[n * m.U + k];
      for (int k = 0; k < m.in; ++k) cat[n * K + m.U + k] = scale * ih[n * m.in + k];
      bias[n] = scale * (bih.data_ptr<float>()[n] + bhh.data_ptr<float>()[n]);
    }
    m.gates = pack(cat.data(), static_cast<int>(g4), K, bias.data(), nullptr);
    m.bias0 = m.gates.bias;
    const float* h = h0c.data_ptr<float>();
    for (int64_t n = 0; n < g4; ++n) {
      double acc = 0.0;
      for (int k = 0; k < m.U; ++k) acc += static_cast<double>(cat[n * K + k]) * h[k];
      m.bias0[n] += static_cast<float>(acc);
    }
  }
  m.out1 = pack(o1w.data_ptr<float>(), static_cast<int>(m1), m.U, o1b.data_ptr<float>(), nullptr);
  m.out2 = pack(o2w.data_ptr<float>(), m.out, static_cast<int>(m1), o2b.data_ptr<float>(), nullptr);
  m.c0.assign(c0c.data_ptr<float>(), c0c.data_ptr<float>() + m.U);
  m.ldz = m.in1.tiles * kNr;
  m.ldxh = m.U + m.in2.tiles * kNr;
  m.ldg = m.gates.tiles * kNr;
  m.ldy1 = m.out1.tiles * kNr;
  m.ldy2 = m.out2.tiles * kNr;
  m.x = xc.data_ptr<float>();
  m.y = y.data_ptr<float>();

  const Kernels& k = kernels();
  const int64_t group = kMr * kPanels, groups = (m.N + group - 1) / group;
  const int set = g_threads.load();
  const int64_t want = at::in_parallel_region() ? 1 : set > 0 ? set : at::get_num_threads();
  const int threads = static_cast<int>(std::max<int64_t>(1, std::min(want, groups)));
  // allocated here, so that nothing in the region throws
  std::vector<Scratch> scratch(static_cast<size_t>(threads), Scratch(m));
  // One OpenMP region (the pool ATen's parallel_for uses) of `threads`, whatever ATen's own setting: the
  // groups are handed out one at a time from a shared counter, so a thread that the OS (or other work on a
  // shared CPU) holds back takes fewer, instead of the others waiting at the end for its fixed share.
  std::atomic<int64_t> next{0};
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    Scratch& s = scratch[static_cast<size_t>(omp_get_thread_num())];
    for (int64_t g = next.fetch_add(1); g < groups; g = next.fetch_add(1)) {
      const int64_t n0 = g * group;
      runGroup(m, k, n0, static_cast<int>(std::min(group, m.N - n0)), s);
    }
  }
  return y;
}

}  // namespace

std::string actionLstmName() {
  return "badgr::action_lstm";
}

std::string actionLstmKernel() {
  return kernels().name;
}

void setActionLstmThreads(int n) {
  TORCH_CHECK(n >= 0, "badgr::action_lstm: threads must be >= 0 (0: ATen's intra-op setting), got ", n);
  g_threads.store(n);
}

int actionLstmThreads() {
  return g_threads.load();
}

TORCH_LIBRARY(badgr, m) {
  m.def(
      "action_lstm(Tensor x, Tensor in1_w, Tensor in1_b, Tensor in2_w, Tensor in2_b, Tensor h0, Tensor c0, "
      "Tensor w_ih, Tensor w_hh, Tensor b_ih, Tensor b_hh, Tensor out1_w, Tensor out1_b, Tensor out2_w, "
      "Tensor out2_b) -> Tensor");
  m.def("action_lstm_kernel() -> str", [] { return std::string(kernels().name); });
  m.def("set_action_lstm_threads(int n) -> ()", [](int64_t n) { setActionLstmThreads(static_cast<int>(n)); });
}

TORCH_LIBRARY_IMPL(badgr, CPU, m) {
  m.impl("action_lstm", &actionLstm);
}

}  // namespace ops
}  // namespace badgr_planner
