"""Shared helpers for the independent derivations (standard library only).

Vectors are Python lists, matrices are lists of rows. Nothing here knows about
robosim's C++ code: every script derives its figures from the exercise text, the
scenario defaults of SCENARIOS.md and the model files, then compares them with the
numbers its test file hard-codes, through `Report`.
"""
import math
import operator
import sys

# ---------------------------------------------------------------- vectors

def vadd(a, b):
    return [x + y for x, y in zip(a, b)]


def vsub(a, b):
    return [x - y for x, y in zip(a, b)]


def vscale(s, a):
    return [s * x for x in a]


def dot(a, b):
    return sum(map(operator.mul, a, b))


def norm(a):
    return math.sqrt(sum(abs(x) ** 2 for x in a))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def skew(v):
    """S(v) with S(v) w = v x w."""
    return [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]]


# ---------------------------------------------------------------- matrices

def zeros(n, m):
    return [[0.0] * m for _ in range(n)]


def eye(n):
    return [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)]


def transpose(A):
    return [list(r) for r in zip(*A)]


def matmul(A, B):
    Bt = transpose(B)
    return [[sum(map(operator.mul, row, col)) for col in Bt] for row in A]


def matvec(A, x):
    return [sum(map(operator.mul, row, x)) for row in A]


def madd(A, B):
    return [[a + b for a, b in zip(ra, rb)] for ra, rb in zip(A, B)]


def msub(A, B):
    return [[a - b for a, b in zip(ra, rb)] for ra, rb in zip(A, B)]


def mscale(s, A):
    return [[s * a for a in r] for r in A]


def diag(d):
    n = len(d)
    return [[d[i] if i == j else 0.0 for j in range(n)] for i in range(n)]


def inv(A):
    """Inverse of a square matrix by Gauss-Jordan elimination with partial pivoting."""
    n = len(A)
    M = [list(map(float, r)) + [1.0 if i == j else 0.0 for j in range(n)] for i, r in enumerate(A)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        if M[p][c] == 0.0:
            raise ZeroDivisionError("singular matrix")
        M[c], M[p] = M[p], M[c]
        piv = M[c][c]
        M[c] = [x / piv for x in M[c]]
        for r in range(n):
            if r != c and M[r][c] != 0.0:
                f = M[r][c]
                M[r] = [x - f * y for x, y in zip(M[r], M[c])]
    return [r[n:] for r in M]


def solve(A, b):
    return matvec(inv(A), b)


def det(A):
    """Determinant by elimination with partial pivoting."""
    n = len(A)
    M = [list(map(float, r)) for r in A]
    d = 1.0
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        if M[p][c] == 0.0:
            return 0.0
        if p != c:
            M[c], M[p] = M[p], M[c]
            d = -d
        d *= M[c][c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            M[r] = [x - f * y for x, y in zip(M[r], M[c])]
    return d


def pinv_full_row_rank(J):
    """J# = J^T (J J^T)^-1 for a wide matrix of full row rank."""
    Jt = transpose(J)
    return matmul(Jt, inv(matmul(J, Jt)))


def weighted_min_norm(A, b, x0, W_inv):
    """argmin 1/2 (x - x0)^T W (x - x0) subject to A x = b (Lagrange/KKT):
    x = x0 + W^-1 A^T (A W^-1 A^T)^-1 (b - A x0)."""
    WiAt = matmul(W_inv, transpose(A))
    lam = solve(matmul(A, WiAt), vsub(b, matvec(A, x0)))
    return vadd(x0, matvec(WiAt, lam))


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def homogeneous(R, p):
    return [R[0] + [p[0]], R[1] + [p[1]], R[2] + [p[2]], [0.0, 0.0, 0.0, 1.0]]


def dh(alpha, a, d, theta):
    """Classical DH: Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha)."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    return [[ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [0.0, sa, ca, d],
            [0.0, 0.0, 0.0, 1.0]]


# ---------------------------------------------------------------- numerics

def rk4_step(f, t, x, h):
    """One classical Runge-Kutta step of x' = f(t, x)."""
    k1 = f(t, x)
    k2 = f(t + h / 2, [xi + h / 2 * ki for xi, ki in zip(x, k1)])
    k3 = f(t + h / 2, [xi + h / 2 * ki for xi, ki in zip(x, k2)])
    k4 = f(t + h, [xi + h * ki for xi, ki in zip(x, k3)])
    return [xi + h / 6 * (a + 2 * b + 2 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]


def rk4(f, x0, t_end, h, observe=None):
    """Integrates x' = f(t, x) from t = 0 to t_end with a fixed step h (t_end/h whole)."""
    n = int(round(t_end / h))
    x, t = list(x0), 0.0
    if observe:
        observe(t, x)
    for k in range(n):
        x = rk4_step(f, t, x, h)
        t = (k + 1) * h
        if observe:
            observe(t, x)
    return x


def bisect(f, a, b, tol=1e-15, it=200):
    """A root of a scalar f in [a, b], f(a) f(b) <= 0."""
    fa, fb = f(a), f(b)
    if fa == 0:
        return a
    if fb == 0:
        return b
    if fa * fb > 0:
        raise ValueError("no sign change")
    for _ in range(it):
        m = 0.5 * (a + b)
        fm = f(m)
        if fm == 0 or b - a < tol:
            return m
        if fa * fm < 0:
            b, fb = m, fm
        else:
            a, fa = m, fm
    return 0.5 * (a + b)


def newton(F, x0, jac=None, tol=1e-14, it=50, h=1e-7):
    """Newton's method for F(x) = 0 (square system); finite-difference Jacobian if none."""
    x = list(x0)
    for _ in range(it):
        Fx = F(x)
        if norm(Fx) < tol:
            break
        if jac:
            Jx = jac(x)
        else:
            cols = []
            for j in range(len(x)):
                xp = list(x)
                xp[j] += h
                cols.append(vscale(1 / h, vsub(F(xp), Fx)))
            Jx = transpose(cols)
        x = vsub(x, solve(Jx, Fx))
    return x


def golden_max(f, a, b, tol=1e-12):
    """Maximizer of a unimodal f on [a, b] by golden-section search."""
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol:
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return 0.5 * (a + b)


def complex_step_jacobian(F, x, h=1e-30):
    """dF/dx of an analytic F by the complex-step method (exact to rounding): columns
    Im F(x + i h e_j) / h."""
    cols = []
    for j in range(len(x)):
        xc = [complex(v) for v in x]
        xc[j] += 1j * h
        cols.append([v.imag / h for v in F(xc)])
    return transpose(cols)


# ---------------------------------------------------------------- reporting

class Report:
    """Collects "derived vs the test's number" rows and prints them as one table.

    near(name, derived, test_value, tol)  EXPECT_NEAR(actual, test_value, tol)
    below(name, derived, bound)           EXPECT_LT(actual, bound): the derived ideal value is below
    above(name, derived, bound)           EXPECT_GT(actual, bound)
    same(name, derived, test_value)       EXPECT_EQ (strings, counts)
    info(name, value)                     a derived figure the test does not hard-code
    """

    def __init__(self, title):
        self.title = title
        self.rows = []
        self.notes = []

    def near(self, name, derived, expected, tol):
        d = abs(derived - expected)
        self.rows.append((name, _fmt(derived), _fmt(expected), "%.2e" % d, "%.0e" % tol, d <= tol))

    def below(self, name, derived, bound):
        self.rows.append((name, _fmt(derived), "< " + _fmt(bound), "", "", derived < bound))

    def above(self, name, derived, bound):
        self.rows.append((name, _fmt(derived), "> " + _fmt(bound), "", "", derived > bound))

    def same(self, name, derived, expected):
        self.rows.append((name, str(derived), str(expected), "", "==", derived == expected))

    def info(self, name, value):
        self.notes.append("  %s = %s" % (name, value))

    def finish(self):
        head = ("name", "derived", "test's value", "|diff|", "tol", "")
        rows = [head] + [r[:5] + ("ok" if r[5] else "FAIL",) for r in self.rows]
        w = [max(len(str(r[i])) for r in rows) for i in range(6)]
        print(self.title)
        for r in rows:
            print("  " + "  ".join(str(c).ljust(w[i]) for i, c in enumerate(r)).rstrip())
        if self.notes:
            print(" derived figures the test does not hard-code:")
            print("\n".join(self.notes))
        bad = [r[0] for r in self.rows if not r[5]]
        print("%d of %d agree%s" % (len(self.rows) - len(bad), len(self.rows),
                                    "" if not bad else "; DISAGREE: " + ", ".join(bad)))
        sys.exit(1 if bad else 0)


def _fmt(x):
    if isinstance(x, float):
        return "%.15g" % x
    return str(x)


# ---------------------------------------------------------------- planar serial chains

class PlanarChain:
    """Planar nR chain of revolute joints about the plane's normal, link i of length l[i], mass m[i],
    centre of mass at lc[i] along the link and inertia I[i] about it (normal to the plane); gravity
    g0 along -y of the plane (the vertical-plane models: world -z). Absolute link angles
    a_i = q_1 + ... + q_i.

    Lagrangian dynamics M(q) q'' + c(q, q') + g(q) = tau, written from the link velocities
    v_ci = Jv_i q', omega_i = sum_{j<=i} q'_j:
      M = sum_i m_i Jv_i^T Jv_i + I_i Jw_i^T Jw_i            (Jw_i = (1, .., 1, 0, .., 0), constant)
      c = sum_i m_i Jv_i^T (dJv_i/dt q')                     (the velocity-product terms, = C q')
      g = dU/dq, U = sum_i m_i g0 y_ci.
    """

    def __init__(self, l, m, lc, I, g0=9.81):
        self.l, self.m, self.lc, self.I, self.g0 = l, m, lc, I, g0
        self.n = len(l)

    def angles(self, q):
        a, s = [], 0.0
        for x in q:
            s += x
            a.append(s)
        return a

    @staticmethod
    def _sincos(a):
        """sin and cos of the absolute angles, computed once for all the links' sums."""
        return [math.sin(x) for x in a], [math.cos(x) for x in a]

    def _jv(self, a, i, sc=None):
        """Jacobian (2 x n) of the centre of mass of link i (sc: _sincos(a), if already computed)."""
        sa, ca = sc or self._sincos(a)
        cols = []
        for j in range(self.n):
            if j > i:
                cols.append([0.0, 0.0])
                continue
            dx = -sum(self.l[k] * sa[k] for k in range(j, i)) - self.lc[i] * sa[i]
            dy = sum(self.l[k] * ca[k] for k in range(j, i)) + self.lc[i] * ca[i]
            cols.append([dx, dy])
        return transpose(cols)

    def _acc_vel(self, a, w, i, sc=None):
        """dJv_i/dt q' of the centre of mass of link i: the centripetal terms -sum r w^2 (cos, sin)."""
        sa, ca = sc or self._sincos(a)
        ax = -sum(self.l[k] * ca[k] * w[k] ** 2 for k in range(i)) - self.lc[i] * ca[i] * w[i] ** 2
        ay = -sum(self.l[k] * sa[k] * w[k] ** 2 for k in range(i)) - self.lc[i] * sa[i] * w[i] ** 2
        return [ax, ay]

    def M(self, q):
        a = self.angles(q)
        n = self.n
        Mq = zeros(n, n)
        for i in range(n):
            Jv = self._jv(a, i)
            for r in range(n):
                for c in range(n):
                    Mq[r][c] += self.m[i] * (Jv[0][r] * Jv[0][c] + Jv[1][r] * Jv[1][c])
                    if r <= i and c <= i:
                        Mq[r][c] += self.I[i]
        return Mq

    def c(self, q, qd):
        a, w = self.angles(q), self.angles(qd)
        out = [0.0] * self.n
        for i in range(self.n):
            Jv, acc = self._jv(a, i), self._acc_vel(a, w, i)
            for r in range(self.n):
                out[r] += self.m[i] * (Jv[0][r] * acc[0] + Jv[1][r] * acc[1])
        return out

    def g(self, q):
        a = self.angles(q)
        out = [0.0] * self.n
        for i in range(self.n):
            Jv = self._jv(a, i)
            for r in range(self.n):
                out[r] += self.m[i] * self.g0 * Jv[1][r]
        return out

    def dynamics(self, q, qd):
        """M(q), c(q, q'), g(q) in one pass over the links (the same sums as M, c, g)."""
        a, w = self.angles(q), self.angles(qd)
        sc = self._sincos(a)
        n = self.n
        Mq = zeros(n, n)
        cq = [0.0] * n
        gq = [0.0] * n
        for i in range(n):
            Jv, acc, mi = self._jv(a, i, sc), self._acc_vel(a, w, i, sc), self.m[i]
            for r in range(n):
                jr0, jr1 = Jv[0][r], Jv[1][r]
                cq[r] += mi * (jr0 * acc[0] + jr1 * acc[1])
                gq[r] += mi * self.g0 * jr1
                row = Mq[r]
                for c in range(n):
                    row[c] += mi * (jr0 * Jv[0][c] + jr1 * Jv[1][c]) + (self.I[i] if (r <= i and c <= i) else 0.0)
        return Mq, cq, gq

    def fk(self, q):
        a = self.angles(q)
        return [sum(self.l[k] * math.cos(a[k]) for k in range(self.n)),
                sum(self.l[k] * math.sin(a[k]) for k in range(self.n))]

    def J(self, q):
        """Tip Jacobian (2 x n)."""
        a = self.angles(q)
        return [[-sum(self.l[k] * math.sin(a[k]) for k in range(j, self.n)) for j in range(self.n)],
                [sum(self.l[k] * math.cos(a[k]) for k in range(j, self.n)) for j in range(self.n)]]

    def Jdot_qd(self, q, qd):
        """dJ/dt q' of the tip: -sum_k l_k w_k^2 (cos a_k, sin a_k)."""
        a, w = self.angles(q), self.angles(qd)
        return [-sum(self.l[k] * math.cos(a[k]) * w[k] ** 2 for k in range(self.n)),
                -sum(self.l[k] * math.sin(a[k]) * w[k] ** 2 for k in range(self.n))]

    def kinetic(self, q, qd):
        return 0.5 * dot(qd, matvec(self.M(q), qd))


def uniform_rods(n, length=1.0, mass=1.0, g0=9.81):
    """n equal uniform thin rods, as the exercises state: m L^2 / 12 about the centre, normal to the
    rod (0.0833333 kg m^2 for 1 m, 1 kg)."""
    I = mass * length ** 2 / 12
    return PlanarChain([length] * n, [mass] * n, [length / 2] * n, [I] * n, g0)
