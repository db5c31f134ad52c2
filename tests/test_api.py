"""The numpy interface: dtypes, shapes, out=, and clear errors on bad input."""
import math

import numpy as np
import pytest

import mcwarp

U = np.random.default_rng(0).random((7, 2))


def test_lecture_example_works():
    w = mcwarp.square_to_cosine_hemisphere(np.random.default_rng(0).random((5, 2)))
    assert w.shape == (5, 3) and w.dtype == np.float64
    assert np.all(np.isfinite(w))
    assert np.allclose(np.sum(w * w, axis=-1), 1.0)


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_dtype_is_preserved(dtype):
    u = U.astype(dtype)
    w = mcwarp.square_to_phong_lobe(u, 10.0)
    assert w.dtype == dtype
    assert mcwarp.square_to_phong_lobe_pdf(w, 10.0).dtype == dtype
    assert mcwarp.phong_lobe_to_square(w, 10.0).dtype == dtype


def test_integers_become_float64_and_float16_float32():
    assert mcwarp.square_to_uniform_disk(np.array([[0, 1], [1, 0]])).dtype == np.float64
    assert mcwarp.square_to_uniform_disk(U.astype(np.float16)).dtype == np.float32


def test_dtype_keyword_forces_precision():
    assert mcwarp.square_to_uniform_sphere(U, dtype=np.float32).dtype == np.float32
    with pytest.raises(TypeError, match="dtype must be float32 or float64"):
        mcwarp.square_to_uniform_sphere(U, dtype=np.int32)


@pytest.mark.parametrize("bad", [U.astype(np.complex128), np.array([["a", "b"]]), U.astype(np.longdouble)])
def test_unsupported_dtypes_are_refused(bad):
    if bad.dtype == np.longdouble and np.dtype(np.longdouble) == np.dtype(np.float64):
        pytest.skip("long double is double on this platform")
    with pytest.raises(TypeError, match="square_to_uniform_sphere: u must be"):
        mcwarp.square_to_uniform_sphere(bad)


def test_leading_shapes_are_kept():
    u = np.random.default_rng(1).random((3, 4, 2))
    w = mcwarp.square_to_uniform_hemisphere(u)
    assert w.shape == (3, 4, 3)
    assert mcwarp.square_to_uniform_hemisphere_pdf(w).shape == (3, 4)
    assert mcwarp.uniform_hemisphere_to_square(w).shape == (3, 4, 2)
    assert mcwarp.square_to_uniform_hemisphere(np.array([0.25, 0.5])).shape == (3,)
    assert mcwarp.square_to_uniform_hemisphere(np.empty((0, 2))).shape == (0, 3)


def test_non_contiguous_input_is_handled():
    u = np.random.default_rng(2).random((10, 4))[:, ::2]
    assert not u.flags.c_contiguous
    np.testing.assert_array_equal(mcwarp.square_to_uniform_disk(u),
                                  mcwarp.square_to_uniform_disk(np.ascontiguousarray(u)))


@pytest.mark.parametrize("shape", [(5,), (5, 3), (2, 5, 1), ()])
def test_wrong_shape_is_a_value_error_naming_the_shape(shape):
    with pytest.raises(ValueError, match=r"u must have shape \(\.\.\., 2\), got"):
        mcwarp.square_to_uniform_disk(np.zeros(shape))
    with pytest.raises(ValueError, match=r"w must have shape \(\.\.\., 3\)"):
        mcwarp.square_to_uniform_sphere_pdf(np.zeros((4, 2)))


def test_out_parameter():
    out = np.empty((7, 3))
    res = mcwarp.square_to_uniform_sphere(U, out=out)
    assert res is out
    np.testing.assert_array_equal(out, mcwarp.square_to_uniform_sphere(U))
    with pytest.raises(ValueError, match=r"out must have shape \(7, 3\)"):
        mcwarp.square_to_uniform_sphere(U, out=np.empty((7, 2)))
    with pytest.raises(TypeError, match="out must have dtype float64"):
        mcwarp.square_to_uniform_sphere(U, out=np.empty((7, 3), np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        mcwarp.square_to_uniform_sphere(U, out=np.empty((3, 7)).T)
    with pytest.raises(TypeError, match="out must be a numpy array"):
        mcwarp.square_to_uniform_sphere(U, out=[0.0] * 21)


@pytest.mark.parametrize("u", [[[1.5, 0.5]], [[-0.1, 0.5]], [[math.nan, 0.5]], [[0.5, math.inf]]])
def test_u_outside_unit_square_is_a_value_error(u):
    with pytest.raises(ValueError, match=r"u must lie in \[0, 1\].*1 of 2 values"):
        mcwarp.square_to_cosine_hemisphere(np.array(u))


def test_non_finite_points_are_a_value_error():
    with pytest.raises(ValueError, match="w must be finite"):
        mcwarp.square_to_cosine_hemisphere_pdf(np.array([[0.0, math.nan, 1.0]]))
    with pytest.raises(ValueError, match="p must be finite"):
        mcwarp.uniform_disk_to_square(np.array([[math.inf, 0.0]]))


@pytest.mark.parametrize("fn, args, message", [
    (mcwarp.square_to_phong_lobe, (-1.0,), r"exponent must be finite and >= 0.*got -1.0"),
    (mcwarp.square_to_phong_lobe, (math.nan,), r"exponent must be finite and >= 0"),
    (mcwarp.square_to_phong_lobe, (math.inf,), r"exponent must be finite and >= 0"),
    (mcwarp.square_to_phong_lobe_pdf, (-2.0,), r"exponent must be"),
    (mcwarp.phong_lobe_to_square, (-2.0,), r"exponent must be"),
    (mcwarp.square_to_uniform_cone, (0.0,), r"half_angle must be in radians, 0 < half_angle <= pi"),
    (mcwarp.square_to_uniform_cone, (4.0,), r"half_angle must be"),
    (mcwarp.square_to_phong_lobe_axis, (10.0, (0, 0, 0)), r"axis must be three finite numbers"),
    (mcwarp.square_to_phong_lobe_axis, (10.0, (0, math.nan, 1)), r"axis must be"),
    (mcwarp.square_to_phong_lobe_axis, (-1.0, (0, 0, 1)), r"exponent must be"),
])
def test_bad_parameters_are_value_errors_naming_the_parameter(fn, args, message):
    x = U if fn.__name__.startswith("square_to") and not fn.__name__.endswith("_pdf") else \
        mcwarp.square_to_uniform_sphere(U)
    with pytest.raises(ValueError, match=message):
        fn(x, *args)


def test_parameter_type_and_count_errors():
    with pytest.raises(TypeError, match="exponent must be a real number"):
        mcwarp.square_to_phong_lobe(U, "10")
    with pytest.raises(TypeError, match="exponent must be a real number"):
        mcwarp.square_to_phong_lobe(U, [1.0, 2.0])
    with pytest.raises(TypeError, match="exponent must be a real number"):
        mcwarp.square_to_phong_lobe(U, True)
    with pytest.raises(ValueError, match=r"axis must have shape \(3,\), got \(2,\)"):
        mcwarp.square_to_phong_lobe_axis(U, 1.0, (0.0, 1.0))
    with pytest.raises(TypeError, match="missing 1 required positional argument: 'exponent'"):
        mcwarp.square_to_phong_lobe(U)
    with pytest.raises(TypeError, match="takes 1 positional argument but 2 were given"):
        mcwarp.square_to_uniform_disk(U, 3.0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'n'"):
        mcwarp.square_to_phong_lobe(U, n=3.0)


def test_axis_is_normalised_and_numpy_scalars_accepted():
    a = mcwarp.square_to_phong_lobe_axis(U, np.float32(50.0), np.array([0.0, 0.0, 5.0]))
    b = mcwarp.square_to_phong_lobe(U, 50.0)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-15)


def test_pdf_is_zero_outside_support():
    w_below = np.array([[0.0, 0.6, -0.8]])
    assert mcwarp.square_to_cosine_hemisphere_pdf(w_below)[0] == 0
    assert mcwarp.square_to_uniform_hemisphere_pdf(w_below)[0] == 0
    assert mcwarp.square_to_phong_lobe_pdf(w_below, 5.0)[0] == 0
    assert mcwarp.square_to_uniform_cone_pdf(np.array([[0.6, 0.0, 0.8]]), 0.5)[0] == 0
    assert mcwarp.square_to_uniform_disk_pdf(np.array([[0.8, 0.7]]))[0] == 0
    assert mcwarp.square_to_uniform_disk_concentric_pdf(np.array([[1.0001, 0.0]]))[0] == 0
    axis = np.array([0.0, 0.6, 0.8])
    assert mcwarp.square_to_phong_lobe_axis_pdf(-axis[None], 3.0, axis)[0] == 0


def test_gil_free_calls_are_thread_safe():
    from concurrent.futures import ThreadPoolExecutor
    u = np.random.default_rng(3).random((200000, 2))
    ref = mcwarp.square_to_phong_lobe(u, 100.0)
    with ThreadPoolExecutor(2) as ex:
        results = list(ex.map(lambda _: mcwarp.square_to_phong_lobe(u, 100.0), range(4)))
    for r in results:
        np.testing.assert_array_equal(r, ref)


@pytest.mark.parametrize("axis", [(0, 0, 1), (0, 0, -1), (1e-8, 0, -1), (0.36, 0.48, 0.8), (1, 0, 0)])
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_frame_rotations_are_orthonormal_and_inverse(axis, dtype):
    v = np.eye(3, dtype=dtype)
    basis = mcwarp.frame_to_world(v, axis)
    assert basis.dtype == dtype and np.all(np.isfinite(basis))
    eps = np.finfo(dtype).eps
    np.testing.assert_allclose(basis.astype(np.float64) @ basis.T.astype(np.float64), np.eye(3), atol=8 * eps)
    a = np.asarray(axis, np.float64) / np.linalg.norm(axis)
    np.testing.assert_allclose(basis[2], a, atol=4 * eps)
    x = np.random.default_rng(4).normal(size=(100, 3)).astype(dtype)
    back = mcwarp.frame_to_local(mcwarp.frame_to_world(x, axis), axis)
    assert np.all(np.isfinite(back))
    np.testing.assert_allclose(back, x, atol=32 * eps * np.abs(x).max())


def test_frame_argument_errors():
    with pytest.raises(ValueError, match="axis must be three finite numbers"):
        mcwarp.frame_to_world(np.ones((2, 3)), (0, 0, 0))
    with pytest.raises(ValueError, match=r"v must have shape \(\.\.\., 3\)"):
        mcwarp.frame_to_world(np.ones((2, 2)), (0, 0, 1))


def test_read_only_input_and_in_place_output():
    u = np.random.default_rng(5).random((9, 2))
    ref = mcwarp.square_to_uniform_disk_concentric(u)
    frozen = u.copy()
    frozen.setflags(write=False)
    np.testing.assert_array_equal(mcwarp.square_to_uniform_disk_concentric(frozen), ref)
    # each point is read before its result is written, so out may alias a same-shape input
    mcwarp.square_to_uniform_disk_concentric(u, out=u)
    np.testing.assert_array_equal(u, ref)
    with pytest.raises(ValueError, match="writeable"):
        mcwarp.square_to_uniform_disk_concentric(ref, out=frozen)
