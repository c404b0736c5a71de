// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The random number generator of the Monte Carlo method (JJF 1059.2-2012 / GUM-S1) and of the
// GUM's sampled last stage (docs/uncertainty.md U7, U8): xoshiro256** (Blackman and Vigna) seeded
// by splitmix64, uniform deviates from its 53 high bits and normal ones by the ziggurat.
// Deterministic for a given seed.

#include <cmath>
#include <cstdint>

namespace brakelab::core::uncertainty_internal {

/// xoshiro256** with ziggurat normals.
struct Rng {
    std::uint64_t s[4];
    explicit Rng(std::uint64_t seed)
    {
        for (std::uint64_t &x : s) { // splitmix64
            seed += 0x9E3779B97F4A7C15ull;
            std::uint64_t z = seed;
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            x = z ^ (z >> 31);
        }
    }
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    [[gnu::always_inline]] std::uint64_t next()
    {
        const std::uint64_t r = rotl(s[1] * 5, 7) * 9;
        const std::uint64_t t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = rotl(s[3], 45);
        return r;
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; } // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// A standard normal deviate: the ziggurat of Marsaglia and Tsang (2000), 128 layers (their
    /// RNOR, with 32 bits of the generator's output per try).
    double normal()
    {
        const Ziggurat &z = ziggurat();
        const std::int32_t hz = std::int32_t(std::uint32_t(next() >> 32));
        const std::uint32_t iz = std::uint32_t(hz) & 127u;
        if (std::uint32_t(hz < 0 ? -std::int64_t(hz) : hz) < z.k[iz]) [[likely]]
            return double(hz) * z.w[iz];
        return normalSlow(hz, iz);
    }

    /// The ziggurat's wedges and tail (about 1 % of the draws).
    [[gnu::noinline]] double normalSlow(std::int32_t hz, std::uint32_t iz)
    {
        const Ziggurat &z = ziggurat();
        for (;;) {
            const double x = double(hz) * z.w[iz];
            if (iz == 0) {
                // The tail beyond r (Marsaglia 1964).
                constexpr double r = 3.442619855899;
                double a, b;
                do {
                    a = -std::log(1.0 - uniform()) / r;
                    b = -std::log(1.0 - uniform());
                } while (b + b < a * a);
                return hz > 0 ? r + a : -r - a;
            }
            if (z.f[iz] + uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x))
                return x;
            hz = std::int32_t(std::uint32_t(next() >> 32));
            iz = std::uint32_t(hz) & 127u;
            if (std::uint32_t(hz < 0 ? -std::int64_t(hz) : hz) < z.k[iz])
                return double(hz) * z.w[iz];
        }
    }

private:
    struct Ziggurat {
        std::uint32_t k[128];
        double w[128], f[128];
        Ziggurat()
        {
            constexpr double m1 = 2147483648.0, vn = 9.91256303526217e-3;
            double dn = 3.442619855899, tn = dn;
            const double q = vn / std::exp(-0.5 * dn * dn);
            k[0] = std::uint32_t((dn / q) * m1);
            k[1] = 0;
            w[0] = q / m1;
            w[127] = dn / m1;
            f[0] = 1.0;
            f[127] = std::exp(-0.5 * dn * dn);
            for (int i = 126; i >= 1; --i) {
                dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
                k[i + 1] = std::uint32_t((dn / tn) * m1);
                tn = dn;
                f[i] = std::exp(-0.5 * dn * dn);
                w[i] = dn / m1;
            }
        }
    };
    static const Ziggurat &ziggurat()
    {
        return s_ziggurat;
    }
    static const Ziggurat s_ziggurat;
};

/// One 64-bit seed from four (the user's seed, the run, the block, the chunk): every stream of
/// trials has its own, whatever the number of threads.
inline std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d)
{
    std::uint64_t h = 0x243F6A8885A308D3ull;
    for (std::uint64_t v : {a, b, c, d}) {
        h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h *= 0xFF51AFD7ED558CCDull;
    }
    return h;
}

} // namespace brakelab::core::uncertainty_internal
