// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <span>
#include <vector>

namespace brakelab::core {

/// Zero-phase low-pass filter for evaluation data, ISO 15037-2 4.3.5: pass band 0-2 Hz with gain
/// 1 +- 0.005, stop band starting between 6 and 10 Hz with gain <= 0.01, no phase shift.
///
/// Realisation: a Butterworth low-pass (bilinear transform, cut-off pre-warped) run forward and
/// backward (filtfilt), so the net response is |H(f)|^2 with zero phase. Order 4 and a 5 Hz
/// cut-off meet the mask at 20, 50 and 100 Hz sample rates: at 2 Hz the net gain is
/// 1/(1+(2/5)^8) = 0.99934; the gain falls below 0.01 from 8.9 Hz (100 Hz sampling) or 6.7 Hz
/// (20 Hz sampling, where the bilinear zero sits at the 10 Hz Nyquist frequency). The test
/// tests/core/tst_zero_phase_filter.cpp measures the response with sinusoids and checks the mask.
/// docs/processing.md gives the reasoning for the cut-off.
class ZeroPhaseFilter
{
public:
    static constexpr int kDefaultOrder = 4;
    static constexpr double kDefaultCutoffHz = 5.0;

    /// Designs the filter for sample rate fsHz. order must be even (2 to 16).
    explicit ZeroPhaseFilter(double sampleRateHz, double cutoffHz = kDefaultCutoffHz,
                             int order = kDefaultOrder);

    /// Filters x in place, forward then backward, with odd-reflection padding at both ends so the
    /// ends do not droop (the convention of scipy.signal.filtfilt). Inputs shorter than 2 samples
    /// are left unchanged.
    void apply(std::span<double> x) const;
    /// Which ends of a stretch are the signal's own ends (padded as apply() does) and which are
    /// cuts out of a longer signal, not padded: the filter runs in from the steady state of the
    /// cut's sample. The uncertainty evaluation transposes the filter over stretches cut out of
    /// a block of the log this way.
    struct Ends {
        bool start = true, end = true;
    };
    /// apply() with the given ends (apply(x) is apply(x, {true, true})).
    void apply(std::span<double> x, Ends ends) const;

    /// The transpose (adjoint) of apply() as a linear map of R^n: for every x and y,
    /// <apply(x), y> = <x, applyTranspose(y)>. The uncertainty evaluation carries a figure's
    /// sensitivity to the filtered samples back to the recorded ones with it.
    void applyTranspose(std::span<double> y) const;
    /// applyTranspose() of `columns` signals at once, stored row by row (sample k of column c at
    /// y[k * columns + c]): the same arithmetic, one pass over the memory.
    void applyTransposeColumns(std::span<double> y, std::size_t columns) const;
    /// The transpose of apply(x, ends), columns as above.
    void applyTransposeColumns(std::span<double> y, std::size_t columns, Ends ends) const;

    /// Net (forward-backward) amplitude response at frequency fHz, from the design. The test
    /// measures the response independently; this is for documentation and the GUI.
    double designGain(double fHz) const;

    double sampleRateHz() const { return m_fs; }
    double cutoffHz() const { return m_fc; }
    int order() const { return m_order; }

private:
    struct Biquad {
        double b0, b1, b2, a1, a2; // a0 normalised to 1
    };
    /// The cascade in time order, or with `reversed` over the samples in reverse order in place
    /// (reverse, run, reverse without the two copies: the same arithmetic).
    void runForward(std::span<double> x, bool reversed = false) const;
    /// The cascade's states, so that one run goes on over several stretches of memory (apply():
    /// a pad, the samples in place, the other pad) with the arithmetic of one.
    struct Cascade {
        std::array<double, 8> z1{}, z2{};
    };
    /// Starts the cascade in the steady state of its first input `x0`; its output.
    double start(Cascade &s, double x0) const;
    /// Goes on over `count` samples at x, x + step, ..., in place.
    void run(Cascade &s, double *x, std::ptrdiff_t step, std::size_t count) const;
    /// runForward's transpose over `columns` interleaved columns; `reversed` as runForward's.
    void runForwardTranspose(std::span<double> y, std::size_t columns, bool reversed = false) const;

    double m_fs;
    double m_fc;
    int m_order;
    std::vector<Biquad> m_sections;
};

} // namespace brakelab::core
