// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/zero_phase_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <utility>
#include <numbers>

namespace brakelab::core {

ZeroPhaseFilter::ZeroPhaseFilter(double sampleRateHz, double cutoffHz, int order)
    : m_fs(sampleRateHz), m_fc(cutoffHz), m_order(std::clamp(order + (order & 1), 2, 16))
{
    // The cut-off must stay below Nyquist; clamp for very low rates (the data-rate check of
    // GB/T 44415 5.4.1.3 flags such runs anyway).
    const double fc = std::min(m_fc, 0.45 * m_fs);
    const double k = std::tan(std::numbers::pi * fc / m_fs);
    const double k2 = k * k;
    // Butterworth pole pairs: damping q = 2 sin((2i+1) pi / (2n)), i = 0 .. n/2-1.
    for (int i = 0; i < m_order / 2; ++i) {
        const double q = 2.0 * std::sin((2.0 * i + 1.0) * std::numbers::pi / (2.0 * m_order));
        const double norm = 1.0 / (1.0 + q * k + k2);
        Biquad s{};
        s.b0 = k2 * norm;
        s.b1 = 2.0 * s.b0;
        s.b2 = s.b0;
        s.a1 = 2.0 * (k2 - 1.0) * norm;
        s.a2 = (1.0 - q * k + k2) * norm;
        m_sections.push_back(s);
    }
}

double ZeroPhaseFilter::designGain(double fHz) const
{
    const std::complex<double> z = std::polar(1.0, 2.0 * std::numbers::pi * fHz / m_fs);
    const std::complex<double> zi = 1.0 / z;
    std::complex<double> h = 1.0;
    for (const Biquad &s : m_sections)
        h *= (s.b0 + s.b1 * zi + s.b2 * zi * zi) / (1.0 + s.a1 * zi + s.a2 * zi * zi);
    return std::norm(h); // |H|^2: forward and backward pass
}

double ZeroPhaseFilter::start(Cascade &st, double in) const
{
    // Transposed direct form II per section, started in the steady state of the section's first
    // input sample so that a constant signal passes unchanged from the very first sample.
    const std::size_t ns = m_sections.size();
    for (std::size_t i = 0; i < ns; ++i) {
        const Biquad &s = m_sections[i];
        const double gain = (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);
        const double y0 = gain * in;
        st.z2[i] = s.b2 * in - s.a2 * y0;
        st.z1[i] = s.b1 * in - s.a1 * y0 + st.z2[i];
        const double out = s.b0 * in + st.z1[i];
        st.z1[i] = s.b1 * in - s.a1 * out + st.z2[i];
        st.z2[i] = s.b2 * in - s.a2 * out;
        in = out;
    }
    return in;
}

void ZeroPhaseFilter::run(Cascade &st, double *x, std::ptrdiff_t step, std::size_t count) const
{
    // The sections run as a cascade sample by sample (the same arithmetic as one section after
    // the other, with one pass over the memory).
    const std::size_t ns = m_sections.size();
    auto at = [x, step](std::size_t k) -> double & { return x[std::ptrdiff_t(k) * step]; };
    if (ns == 2) {
        // Order 4, the evaluation's filter: the states in registers.
        const Biquad &s0 = m_sections[0], &s1 = m_sections[1];
        double p1 = st.z1[0], p2 = st.z2[0], q1 = st.z1[1], q2 = st.z2[1];
        for (std::size_t k = 0; k < count; ++k) {
            const double a = at(k);
            const double b = s0.b0 * a + p1;
            p1 = s0.b1 * a - s0.a1 * b + p2;
            p2 = s0.b2 * a - s0.a2 * b;
            const double c = s1.b0 * b + q1;
            q1 = s1.b1 * b - s1.a1 * c + q2;
            q2 = s1.b2 * b - s1.a2 * c;
            at(k) = c;
        }
        st.z1[0] = p1;
        st.z2[0] = p2;
        st.z1[1] = q1;
        st.z2[1] = q2;
        return;
    }
    for (std::size_t k = 0; k < count; ++k) {
        double in = at(k);
        for (std::size_t i = 0; i < ns; ++i) {
            const Biquad &s = m_sections[i];
            const double out = s.b0 * in + st.z1[i];
            st.z1[i] = s.b1 * in - s.a1 * out + st.z2[i];
            st.z2[i] = s.b2 * in - s.a2 * out;
            in = out;
        }
        at(k) = in;
    }
}

void ZeroPhaseFilter::runForward(std::span<double> samples, bool reversed) const
{
    // Sample k is x[k]: samples[k], or reversed samples[n - 1 - k].
    const std::size_t n = samples.size();
    if (n == 0)
        return;
    double *const x = reversed ? samples.data() + (n - 1) : samples.data();
    const std::ptrdiff_t step = reversed ? -1 : 1;
    Cascade st;
    x[0] = start(st, x[0]);
    run(st, x + step, step, n - 1);
}

namespace {

/// One section's transpose over `C` interleaved columns (C known at compile time, so that the
/// states stay in registers and the column loop vectorises). On x86-64 a clone for AVX2 is
/// chosen at load time where the processor has it (GCC; Clang does not clone templates): the
/// columns are independent, so the wider vectors give the same sums bit for bit (no FMA: the
/// same roundings as the default clone).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define BRAKELAB_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define BRAKELAB_VECTOR_CLONES
#endif
template<std::size_t C>
BRAKELAB_VECTOR_CLONES void sectionTranspose(double *y, std::ptrdiff_t step, std::size_t n,
                                             double b0, double b1, double b2, double a1, double a2)
{
    // Row k is y + k step: step C in time order, -C over the rows in reverse order (y then points
    // at the last row).
    // <h, y>: the zero-input response from the initial state of x[0] = 1.
    const double gain = (b0 + b1 + b2) / (1.0 + a1 + a2);
    double h2 = b2 - a2 * gain;
    double h1 = b1 - a1 * gain + h2;
    // The response decays geometrically: past 1e-17 of its start its terms are below the
    // rounding of every sample the dot product is added to.
    std::array<double, C> dot{}, z1{}, z2{};
    const double tiny = 1e-17 * std::max(std::abs(h1), std::abs(h2));
    for (std::size_t k = 0; k < n; ++k) {
        const double out = h1;
        h1 = -a1 * out + h2;
        h2 = -a2 * out;
        if (std::abs(out) < tiny && std::abs(h1) < tiny)
            break;
        const double *row = y + std::ptrdiff_t(k) * step;
        for (std::size_t c = 0; c < C; ++c)
            dot[c] += out * row[c];
    }
    // reverse(H reverse(y)): the zero-state filter run backwards in time.
    for (std::size_t k = n; k-- > 0;) {
        double *row = y + std::ptrdiff_t(k) * step;
        for (std::size_t c = 0; c < C; ++c) {
            const double in = row[c];
            const double out = b0 * in + z1[c];
            z1[c] = b1 * in - a1 * out + z2[c];
            z2[c] = b2 * in - a2 * out;
            row[c] = out;
        }
    }
    for (std::size_t c = 0; c < C; ++c)
        y[c] += dot[c];
}

template<std::size_t... I>
void sectionTransposeDispatch(std::size_t cols, double *y, std::ptrdiff_t step, std::size_t n,
                              double b0, double b1, double b2, double a1, double a2,
                              std::index_sequence<I...>)
{
    ((cols == I + 1 ? sectionTranspose<I + 1>(y, step, n, b0, b1, b2, a1, a2) : void()), ...);
}

} // namespace

void ZeroPhaseFilter::runForwardTranspose(std::span<double> y, std::size_t cols,
                                          bool reversed) const
{
    // runForward is S_K o ... o S_1; its transpose applies S_1^T last. One section maps x to
    // H x + x[0] h, with H the zero-state response (lower triangular Toeplitz) and h the response
    // of the steady initial state for x[0] = 1 to zero input; its transpose is
    // reverse(H reverse(y)) + e_0 <h, y>. Columns are independent (row-major storage).
    const std::size_t n = y.size() / cols;
    if (n == 0)
        return;
    // Row k of the sequence the sections run over: in time order, or reversed.
    auto rowOf = [&](std::size_t k) { return reversed ? n - 1 - k : k; };
    double *const first = y.data() + rowOf(0) * cols;
    const std::ptrdiff_t step = reversed ? -std::ptrdiff_t(cols) : std::ptrdiff_t(cols);
    for (auto it = m_sections.rbegin(); it != m_sections.rend(); ++it) {
        const Biquad &s = *it;
        if (cols <= 16) {
            sectionTransposeDispatch(cols, first, step, n, s.b0, s.b1, s.b2, s.a1, s.a2,
                                     std::make_index_sequence<16>{});
            continue;
        }
        for (std::size_t c0 = 0; c0 < cols; ++c0) { // more columns than unrolled: one by one
            std::vector<double> col(n);
            for (std::size_t k = 0; k < n; ++k)
                col[k] = y[rowOf(k) * cols + c0];
            sectionTranspose<1>(col.data(), 1, n, s.b0, s.b1, s.b2, s.a1, s.a2);
            for (std::size_t k = 0; k < n; ++k)
                y[rowOf(k) * cols + c0] = col[k];
        }
    }
}

void ZeroPhaseFilter::applyTranspose(std::span<double> y) const
{
    applyTransposeColumns(y, 1);
}

void ZeroPhaseFilter::applyTransposeColumns(std::span<double> y, std::size_t cols) const
{
    applyTransposeColumns(y, cols, Ends{});
}

void ZeroPhaseFilter::applyTransposeColumns(std::span<double> y, std::size_t cols, Ends ends) const
{
    const std::size_t n = y.size() / cols;
    if (n < 2)
        return;
    // apply() = crop o reverse o F o reverse o F o pad; the transpose runs backwards through it.
    const std::size_t padLength = std::min<std::size_t>(
        n - 1, std::max<std::size_t>(3 * m_order, static_cast<std::size_t>(std::lround(m_fs))));
    const std::size_t pad = ends.start ? padLength : 0, padEnd = ends.end ? padLength : 0;
    const std::size_t rows = n + pad + padEnd;
    std::vector<double> buf(rows * cols, 0.0);
    std::copy(y.begin(), y.end(), buf.begin() + static_cast<std::ptrdiff_t>(pad * cols));
    // (reverse F reverse)^T then F^T: the first over the rows in reverse order in place.
    runForwardTranspose(buf, cols, true);
    runForwardTranspose(buf, cols);
    // pad^T: buf[i] = 2 x[0] - x[pad - i], buf[pad + n + i] = 2 x[n-1] - x[n-2-i].
    std::copy(buf.begin() + std::ptrdiff_t(pad * cols), buf.begin() + std::ptrdiff_t((pad + n) * cols),
              y.begin());
    for (std::size_t i = 0; i < pad; ++i)
        for (std::size_t c = 0; c < cols; ++c) {
            const double head = buf[i * cols + c];
            y[c] += 2.0 * head;
            y[(pad - i) * cols + c] -= head;
        }
    for (std::size_t i = 0; i < padEnd; ++i)
        for (std::size_t c = 0; c < cols; ++c) {
            const double tail = buf[(pad + n + i) * cols + c];
            y[(n - 1) * cols + c] += 2.0 * tail;
            y[(n - 2 - i) * cols + c] -= tail;
        }
}

void ZeroPhaseFilter::apply(std::span<double> x) const
{
    apply(x, Ends{});
}

void ZeroPhaseFilter::apply(std::span<double> x, Ends ends) const
{
    const std::size_t n = x.size();
    if (n < 2)
        return;
    // Padding of about one second (at least three times the filter order), limited by the data.
    const std::size_t padLength = std::min<std::size_t>(
        n - 1, std::max<std::size_t>(3 * m_order, static_cast<std::size_t>(std::lround(m_fs))));
    const std::size_t pad = ends.start ? padLength : 0, padEnd = ends.end ? padLength : 0;
    // One run forward over [head pad, x, tail pad] and one backward over it, then cropped to x:
    // the samples filtered in place, the pads apart (a second or so each), so that a one-hour
    // channel is neither copied nor given a second buffer (fresh pages are dear on a virtual
    // machine, core/memory_advice.h). The arithmetic is that of one buffer, sample for sample;
    // the backward run's outputs over the head pad are cropped, so they are not computed.
    // The pads on the stack up to 5 s at 100 Hz (the uncertainty re-filters short copies of a
    // run many times: no allocation there).
    constexpr std::size_t kOnStack = 512;
    std::array<double, kOnStack> headStack, tailStack;
    std::vector<double> headHeap, tailHeap;
    if (pad > kOnStack)
        headHeap.resize(pad);
    if (padEnd > kOnStack)
        tailHeap.resize(padEnd);
    double *const head = pad > kOnStack ? headHeap.data() : headStack.data();
    double *const tail = padEnd > kOnStack ? tailHeap.data() : tailStack.data();
    const double first = x[0];
    const double last = x[n - 1];
    for (std::size_t i = 0; i < pad; ++i)
        head[i] = 2.0 * first - x[pad - i];
    for (std::size_t i = 0; i < padEnd; ++i)
        tail[i] = 2.0 * last - x[n - 2 - i];
    Cascade fwd;
    if (pad > 0) {
        head[0] = start(fwd, head[0]);
        run(fwd, head + 1, 1, pad - 1);
        run(fwd, x.data(), 1, n);
    } else {
        x[0] = start(fwd, x[0]);
        run(fwd, x.data() + 1, 1, n - 1);
    }
    run(fwd, tail, 1, padEnd);
    Cascade bwd; // backwards in time
    if (padEnd > 0) {
        tail[padEnd - 1] = start(bwd, tail[padEnd - 1]);
        if (padEnd > 1)
            run(bwd, tail + (padEnd - 2), -1, padEnd - 1);
        run(bwd, x.data() + (n - 1), -1, n);
    } else {
        x[n - 1] = start(bwd, x[n - 1]);
        run(bwd, x.data() + (n - 1) - 1, -1, n - 1);
    }
}

} // namespace brakelab::core
