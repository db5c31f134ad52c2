/* tests/c/test_profile_scalar.c -- the scalar (inline) API of mcwarp/profile.h, both
 * precisions: parameters out of range give NaN from every function (forward, pdf at
 * points inside and outside the support, inverse), NaN inputs propagate, and the
 * documented clamps hold (u = 0 and 1 give finite samples with a normal pdf > 0).
 * Compiled and run by tests/test_profile.py (test_scalar_api_contract) with the
 * project's warning flags; prints failures and "N passed, N failed".
 */
#include <float.h>
#include <stdio.h>

#include "mcwarp/profile.h"

static int passed, failed;

static void check(int ok, const char *what, int line) {
    if (ok) {
        ++passed;
    } else {
        ++failed;
        printf("FAIL line %d: %s\n", line, what);
    }
}

#define NAN1(e) check(isnan(e), #e " is NaN", __LINE__)
#define NAN2(v) check(isnan((v).x) && isnan((v).y), #v " is NaN", __LINE__)

#define BODY(T, tag, TMIN)                                                                   \
    static void test_##tag(void) {                                                           \
        static const T us[4] = {0, (T)0.25, (T)0.5, 1};                                      \
        int i, k;                                                                            \
        T nan_ = (T)NAN, inf_ = (T)INFINITY;                                                 \
        for (i = 0; i < 4; ++i) {                                                            \
            T u = us[i];                                                                     \
            mcw_vec2_##tag u2 = {u, (T)0.3}, out2 = {2, (T)0.5};                             \
            mcw_vec2_##tag ends_bad[4] = {{-1, 1}, {0, 0}, {0, 0}, {0, 1}};                  \
            mcw_vec4_##tag corners_bad[3] = {{0, 0, 0, 0}, {1, -1, 1, 1}, {1, 1, 0, 1}};     \
            T rates_bad[3] = {0, -1, 0}, xmax_bad[3] = {0, -1, 0};                           \
            mcw_vec2_##tag ends_ok = {(T)0.25, (T)1.5};                                      \
            mcw_vec4_##tag corners_ok = {(T)0.5, 2, 1, (T)0.25};                             \
            ends_bad[2].x = nan_;                                                            \
            ends_bad[3].y = inf_;                                                            \
            corners_bad[2].z = nan_;                                                         \
            rates_bad[2] = inf_;                                                             \
            xmax_bad[2] = nan_;                                                              \
            for (k = 0; k < 4; ++k) {                                                        \
                NAN1(mcw_interval_to_linear_##tag(u, ends_bad[k]));                          \
                NAN1(mcw_interval_to_linear_pdf_##tag(u, ends_bad[k]));                      \
                NAN1(mcw_interval_to_linear_pdf_##tag(2, ends_bad[k]));                      \
                NAN1(mcw_linear_to_interval_##tag(u, ends_bad[k]));                          \
            }                                                                                \
            for (k = 0; k < 3; ++k) {                                                        \
                NAN2(mcw_square_to_bilinear_##tag(u2, corners_bad[k]));                      \
                NAN1(mcw_square_to_bilinear_pdf_##tag(u2, corners_bad[k]));                  \
                NAN1(mcw_square_to_bilinear_pdf_##tag(out2, corners_bad[k]));                \
                NAN2(mcw_bilinear_to_square_##tag(u2, corners_bad[k]));                      \
                NAN1(mcw_interval_to_exponential_##tag(u, rates_bad[k], 2));                 \
                NAN1(mcw_interval_to_exponential_pdf_##tag(u, rates_bad[k], 2));             \
                NAN1(mcw_interval_to_exponential_pdf_##tag(-1, rates_bad[k], 2));            \
                NAN1(mcw_exponential_to_interval_##tag(u, rates_bad[k], 2));                 \
                NAN1(mcw_interval_to_exponential_##tag(u, 1, xmax_bad[k]));                  \
                NAN1(mcw_interval_to_exponential_pdf_##tag(u, 1, xmax_bad[k]));              \
                NAN1(mcw_interval_to_exponential_pdf_##tag(-1, 1, xmax_bad[k]));             \
                NAN1(mcw_exponential_to_interval_##tag(u, 1, xmax_bad[k]));                  \
            }                                                                                \
            /* valid parameters: finite samples with a normal pdf > 0, u = 0 and 1 included */ \
            {                                                                                \
                T x;                                                                         \
                mcw_vec2_##tag p;                                                            \
                x = mcw_interval_to_tent_##tag(u);                                           \
                check(mcw_interval_to_tent_pdf_##tag(x) >= TMIN, "tent pdf > 0", __LINE__);  \
                x = mcw_interval_to_linear_##tag(u, ends_ok);                                \
                check(mcw_interval_to_linear_pdf_##tag(x, ends_ok) >= TMIN, "linear pdf > 0", __LINE__); \
                x = mcw_interval_to_exponential_##tag(u, 2, 3);                              \
                check(x <= 3 && mcw_interval_to_exponential_pdf_##tag(x, 2, 3) >= TMIN,       \
                      "exponential in [0, x_max], pdf > 0", __LINE__);                       \
                x = mcw_interval_to_exponential_##tag(u, 2, inf_);                           \
                check(isfinite(x) && mcw_interval_to_exponential_pdf_##tag(x, 2, inf_) >= TMIN, \
                      "untruncated exponential finite, pdf > 0", __LINE__);                  \
                x = mcw_interval_to_std_normal_##tag(u);                                     \
                check(isfinite(x) && mcw_interval_to_std_normal_pdf_##tag(x) >= TMIN,         \
                      "normal finite, pdf > 0", __LINE__);                                   \
                p = mcw_square_to_std_normal_##tag(u2);                                      \
                check(isfinite(p.x) && mcw_square_to_std_normal_pdf_##tag(p) >= TMIN,         \
                      "Box-Muller finite, pdf > 0", __LINE__);                               \
                p = mcw_square_to_bilinear_##tag(u2, corners_ok);                            \
                check(mcw_square_to_bilinear_pdf_##tag(p, corners_ok) >= TMIN, "bilinear pdf > 0", __LINE__); \
                p = mcw_square_to_tent_##tag(u2);                                            \
                check(mcw_square_to_tent_pdf_##tag(p) >= TMIN, "square tent pdf > 0", __LINE__); \
            }                                                                                \
        }                                                                                    \
        {   /* NaN inputs propagate */                                                       \
            mcw_vec2_##tag un = {nan_, (T)0.5}, e = {1, 2};                                  \
            mcw_vec4_##tag c = {1, 2, 3, 4};                                                 \
            NAN1(mcw_interval_to_tent_##tag(nan_));                                          \
            NAN1(mcw_interval_to_tent_pdf_##tag(nan_));                                      \
            NAN1(mcw_tent_to_interval_##tag(nan_));                                          \
            NAN1(mcw_interval_to_linear_##tag(nan_, e));                                     \
            NAN1(mcw_interval_to_linear_pdf_##tag(nan_, e));                                 \
            NAN1(mcw_linear_to_interval_##tag(nan_, e));                                     \
            NAN1(mcw_interval_to_exponential_##tag(nan_, 1, 2));                             \
            NAN1(mcw_interval_to_exponential_pdf_##tag(nan_, 1, 2));                         \
            NAN1(mcw_exponential_to_interval_##tag(nan_, 1, 2));                             \
            NAN1(mcw_interval_to_std_normal_##tag(nan_));                                    \
            NAN1(mcw_interval_to_std_normal_pdf_##tag(nan_));                                \
            NAN1(mcw_std_normal_to_interval_##tag(nan_));                                    \
            NAN1(mcw_square_to_tent_##tag(un).x);                                            \
            NAN1(mcw_square_to_tent_pdf_##tag(un));                                          \
            NAN1(mcw_tent_to_square_##tag(un).x);                                            \
            NAN1(mcw_square_to_bilinear_##tag(un, c).x);                                     \
            NAN1(mcw_square_to_bilinear_pdf_##tag(un, c));                                   \
            NAN1(mcw_bilinear_to_square_##tag(un, c).x);                                     \
            un.x = (T)0.5;                                                                   \
            un.y = nan_;                                                                     \
            NAN2(mcw_bilinear_to_square_##tag(un, c));                                       \
            NAN1(mcw_square_to_bilinear_##tag(un, c).y);                                     \
            NAN1(mcw_std_normal_to_square_##tag(un).x);                                      \
            un.x = nan_;                                                                     \
            NAN1(mcw_square_to_std_normal_##tag(un).x);                                      \
            NAN1(mcw_square_to_std_normal_pdf_##tag(un));                                    \
            NAN1(mcw_std_normal_to_square_##tag(un).x);                                      \
        }                                                                                    \
    }

BODY(float, f32, FLT_MIN)
BODY(double, f64, DBL_MIN)

int main(void) {
    test_f32();
    test_f64();
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
