// Weight functions and the lattice reference values n0 and lambda, against hand sums.

#include "kernel/Kernel.hpp"
#include "kernel/KoshizukaOkaWeight.hpp"
#include "kernel/LinearWeight.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mps;
using namespace mps::kernel;

TEST(WeightFunction, koshizukaOkaValuesAndCutOff)
{
    KoshizukaOkaWeight w;
    EXPECT_DOUBLE_EQ(w(1.0, 2.1), 1.1);
    EXPECT_DOUBLE_EQ(w(0.5, 2.0), 3.0);
    EXPECT_EQ(w(2.1, 2.1), 0.0);
    EXPECT_EQ(w(3.0, 2.1), 0.0);
    EXPECT_DOUBLE_EQ(w(0.0, 2.0), 999.0); // bounded at coincidence
}

TEST(WeightFunction, linearValuesAndCutOff)
{
    LinearWeight w;
    EXPECT_DOUBLE_EQ(w(0.0, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(w(1.0, 2.0), 0.5);
    EXPECT_EQ(w(2.0, 2.0), 0.0);
}

TEST(WeightFunction, derivativeValuesAndCutOff)
{
    KoshizukaOkaWeight ko;
    EXPECT_DOUBLE_EQ(ko.derivative(1.0, 2.0), -2.0); // -re/r^2
    EXPECT_DOUBLE_EQ(ko.derivative(0.5, 2.1), -8.4);
    EXPECT_EQ(ko.derivative(2.1, 2.1), 0.0);
    EXPECT_EQ(ko.derivative(3.0, 2.1), 0.0);
    // below the bound 1e-3 re the weight is held at 999: flat
    EXPECT_EQ(ko.derivative(0.0, 2.0), 0.0);
    EXPECT_EQ(ko.derivative(1e-4, 2.0), 0.0);
    LinearWeight linear;
    EXPECT_DOUBLE_EQ(linear.derivative(1.0, 2.0), -0.5); // -1/re
    EXPECT_DOUBLE_EQ(linear.derivative(0.0, 2.0), -0.5);
    EXPECT_EQ(linear.derivative(2.0, 2.0), 0.0);
}

TEST(WeightFunction, derivativesAreThoseOfTheWeights)
{
    // central differences with h = 1e-6 re over 0.02 re <= r <= 0.98 re: truncation h^2/r^2 <
    // 1e-8 of w' for re/r - 1, exact for the linear weight; rounding below 1e-9 of w'
    const scalar re = 2.1, h = 1e-6 * re;
    const KoshizukaOkaWeight ko;
    const LinearWeight linear;
    for (const WeightFunction* w : {static_cast<const WeightFunction*>(&ko),
                                    static_cast<const WeightFunction*>(&linear)})
        for (int k = 2; k <= 98; ++k)
        {
            const scalar r = 0.01 * k * re;
            const scalar fd = ((*w)(r + h, re) - (*w)(r - h, re)) / (2 * h);
            EXPECT_NEAR(w->derivative(r, re), fd, 1e-7 * std::abs(fd)) << w->name() << " r = " << r;
        }
}

TEST(LatticeReference, twoDimensionalHandSum)
{
    // re = 2.1 L0 on a square lattice: 4 at L0, 4 at sqrt2 L0, 4 at 2 L0 (2.236 is outside)
    const scalar L0 = 0.01, re = 2.1 * L0;
    KoshizukaOkaWeight w;
    const scalar w1 = 2.1 - 1, w2 = 2.1 / std::sqrt(2.0) - 1, w3 = 2.1 / 2 - 1;
    const scalar n0 = 4 * (w1 + w2 + w3);
    const scalar lambda = 4 * (w1 * L0 * L0 + w2 * 2 * L0 * L0 + w3 * 4 * L0 * L0) / n0;
    const LatticeReference ref = latticeReference(w, re, L0, 2);
    EXPECT_NEAR(ref.n0, n0, 1e-12);
    EXPECT_NEAR(ref.lambda, lambda, 1e-18);
    EXPECT_NEAR(ref.n0, 6.5397, 1e-4);
    EXPECT_EQ(ref.neighbours, 12);
}

TEST(LatticeReference, threeDimensionalHandSum)
{
    // 6 at L0, 12 at sqrt2 L0, 8 at sqrt3 L0, 6 at 2 L0 within 2.1 L0
    const scalar L0 = 1, re = 2.1;
    LinearWeight w;
    auto wl = [&](scalar r) { return 1 - r / re; };
    const scalar n0 = 6 * wl(1) + 12 * wl(std::sqrt(2.0)) + 8 * wl(std::sqrt(3.0)) + 6 * wl(2);
    const LatticeReference ref = latticeReference(w, re, L0, 3);
    EXPECT_NEAR(ref.n0, n0, 1e-12);
    EXPECT_EQ(ref.neighbours, 6 + 12 + 8 + 6);
}

TEST(LatticeReference, threeDimensionalHandSumKoshizukaOka)
{
    // the 3-D reference values of the default weight, re = 2.1 L0: 6 at L0, 12 at sqrt2 L0,
    // 8 at sqrt3 L0, 6 at 2 L0
    const scalar L0 = 0.01, re = 2.1 * L0;
    KoshizukaOkaWeight w;
    const scalar w1 = 2.1 - 1, w2 = 2.1 / std::sqrt(2.0) - 1, w3 = 2.1 / std::sqrt(3.0) - 1,
                 w4 = 2.1 / 2 - 1;
    const scalar n0 = 6 * w1 + 12 * w2 + 8 * w3 + 6 * w4;
    const scalar lambda =
        (6 * w1 + 12 * w2 * 2 + 8 * w3 * 3 + 6 * w4 * 4) * L0 * L0 / n0;
    const LatticeReference ref = latticeReference(w, re, L0, 3);
    EXPECT_NEAR(ref.n0, n0, 1e-12);
    EXPECT_NEAR(ref.lambda, lambda, 1e-18);
    EXPECT_NEAR(ref.n0, 14.4186, 1e-4);
    EXPECT_NEAR(ref.lambda / (L0 * L0), 1.7017, 1e-4);
    EXPECT_EQ(ref.neighbours, 32);
}

TEST(Kernel, referencesPerRadius)
{
    const Kernel k(std::make_unique<KoshizukaOkaWeight>(), 2.1, 3.1, 4.0, 1.0, 2);
    EXPECT_NEAR(k.n0(), latticeReference(KoshizukaOkaWeight(), 2.1, 1, 2).n0, 1e-14);
    EXPECT_NEAR(k.n0Gradient(), latticeReference(KoshizukaOkaWeight(), 3.1, 1, 2).n0, 1e-14);
    EXPECT_NEAR(k.lambda(), latticeReference(KoshizukaOkaWeight(), 4.0, 1, 2).lambda, 1e-14);
    EXPECT_DOUBLE_EQ(k.maxRadius(), 4.0);
}
