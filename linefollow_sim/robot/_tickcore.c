/* The compiled tick core: the world's physics substeps and its sensors in C.
 *
 * The same arithmetic as the pure-Python reference (world.py, motors.py, encoders.py,
 * ir_array.py), operation for operation and in the same order, so that a run gives
 * bit-identical results on either path: doubles throughout (float32 pixels are widened
 * before any arithmetic, as Python's memoryview does), no FMA contraction
 * (-ffp-contract=off, set by setup.py), the same libm cos/sin/sqrt/floor that CPython's
 * math module calls. tests/test_tickcore.py runs both paths and compares whole reports.
 *
 * Chipmunk is called through the function addresses pymunk's own cffi module exports
 * (the calls pymunk's properties make underneath), so the extension needs no Chipmunk
 * headers or library of its own.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>

typedef struct { double x, y; } cpVect;
typedef cpVect (*get_vect_fn)(void *);
typedef double (*get_double_fn)(void *);
typedef void (*set_vect_fn)(void *, cpVect);
typedef void (*set_double_fn)(void *, double);
typedef void (*step_fn)(void *, double);

#define MAX_SENSORS 64
#define MAX_POLES 4096
/* An IR count is one of 0..adc_max: up to this many, the ints are made once at init and
 * each reading takes a reference (PyLong_FromLong made, and the frame's end freed, one per
 * count above 256 every tick). */
#define MAX_COUNTS 65536

typedef struct {
    double r, k_long, k_lat, f_max, f_max2, dt, c_duty, c_u, inv_grip, c_force, inv_skid;
    double c_fric, half_play; /* gearbox friction, half the backlash (motors.py) */
    double c_slip, c_corner, v_floor, a_damp, a_r2, fx_max, fy_max; /* slip-ratio tyre */
    int extra, ratio;
    double omega, angle, gap;
} Wheel;

typedef struct {
    PyObject_HEAD
    void *body, *space;
    get_vect_fn get_pos, get_vel;
    get_double_fn get_angle, get_omega;
    set_vect_fn set_force;
    set_double_fn set_torque;
    step_fn space_step;
    Wheel left, right;
    double hb, k2, k_yaw, dt, counts_per_rad;
    double poles[2][MAX_POLES]; /* encoders.py Encoder.poles, left and right */
    int n_poles[2];
    /* IR array */
    Py_buffer pixels; /* float32, rows x cols, C-contiguous */
    int has_pixels;
    Py_ssize_t rows, cols;
    double x0, y1, inv_res, floor_reflectance, forward, half_span, board_reach, dark;
    long adc_max;
    PyObject *counts; /* the ints 0..adc_max, made once (a tuple), or NULL past MAX_COUNTS */
    int n_sensors, rc; /* rc: discharge-time sensors (ir_array.py), else an ADC's */
    /* per sensor: lateral, forward, and (a, b): analog b - a r, rc b + a / (r + dark + ambient) */
    double lat[MAX_SENSORS], fwd[MAX_SENSORS], a[MAX_SENSORS], b[MAX_SENSORS];
    PyObject *refill;   /* () -> float64 buffer of noise, drawn from the run's generator */
    PyObject *noise_obj;
    Py_buffer noise;
    int has_noise;
    Py_ssize_t noise_i;
    PyObject *keep; /* the Python objects whose C memory the pointers above refer to */
    PyTypeObject *frame_type; /* contract.py Frame (a namedtuple), for frame() and tick() */
    int ready;      /* __init__ completed: the pointers above are valid */
} TickCore;

static int read_wheel(PyObject *t, Wheel *w) {
    double v[21];
    if (!PyTuple_Check(t) || PyTuple_GET_SIZE(t) != 21) {
        PyErr_SetString(PyExc_TypeError, "wheel: a tuple of 21 floats");
        return -1;
    }
    for (int i = 0; i < 21; i++) {
        v[i] = PyFloat_AsDouble(PyTuple_GET_ITEM(t, i));
        if (v[i] == -1.0 && PyErr_Occurred()) return -1;
    }
    w->r = v[0]; w->k_long = v[1]; w->k_lat = v[2]; w->f_max = v[3]; w->f_max2 = v[4];
    w->dt = v[5]; w->c_duty = v[6]; w->c_u = v[7]; w->inv_grip = v[8]; w->c_force = v[9];
    w->inv_skid = v[10];
    w->c_fric = v[11];
    w->half_play = v[12];
    w->ratio = v[13] != 0;
    w->c_slip = v[14];
    w->c_corner = v[15];
    w->v_floor = v[16];
    w->a_damp = v[17];
    w->a_r2 = v[18];
    w->fx_max = v[19];
    w->fy_max = v[20];
    w->extra = v[11] > 0 || v[12] > 0 || w->ratio || v[20] != v[19];
    w->omega = 0.0;
    w->angle = 0.0;
    w->gap = 0.0;
    return 0;
}

static void *addr(PyObject *o) {
    return (void *)(uintptr_t)PyLong_AsUnsignedLongLong(o);
}

static void release_state(TickCore *self) {
    self->ready = 0;
    if (self->has_pixels) PyBuffer_Release(&self->pixels);
    self->has_pixels = 0;
    if (self->has_noise) PyBuffer_Release(&self->noise);
    self->has_noise = 0;
    Py_CLEAR(self->noise_obj);
    Py_CLEAR(self->refill);
    Py_CLEAR(self->keep);
    Py_CLEAR(self->frame_type);
    Py_CLEAR(self->counts);
}

static int TickCore_init(TickCore *self, PyObject *args, PyObject *kw) {
    PyObject *fns, *left, *right, *pix, *sensors, *refill, *keep, *body, *space, *poles[2];
    release_state(self); /* __init__ called again: start afresh */
    double counts_per_rad;
    long adc_max;
    if (!PyArg_ParseTuple(args, "O!OOO!O!(dddd)dO!O!OnndddddlddidO!OO", &PyTuple_Type, &fns,
                          &body, &space, &PyTuple_Type, &left, &PyTuple_Type, &right, &self->hb,
                          &self->k2, &self->k_yaw, &self->dt, &counts_per_rad, &PyTuple_Type,
                          &poles[0], &PyTuple_Type, &poles[1], &pix,
                          &self->rows, &self->cols, &self->x0, &self->y1, &self->inv_res,
                          &self->floor_reflectance, &self->forward, &adc_max, &self->half_span,
                          &self->board_reach, &self->rc, &self->dark, &PyTuple_Type, &sensors,
                          &refill, &keep))
        return -1;
    if (PyTuple_GET_SIZE(fns) != 7) {
        PyErr_SetString(PyExc_TypeError, "fns: 7 function addresses");
        return -1;
    }
    self->get_pos = (get_vect_fn)addr(PyTuple_GET_ITEM(fns, 0));
    self->get_vel = (get_vect_fn)addr(PyTuple_GET_ITEM(fns, 1));
    self->get_angle = (get_double_fn)addr(PyTuple_GET_ITEM(fns, 2));
    self->get_omega = (get_double_fn)addr(PyTuple_GET_ITEM(fns, 3));
    self->set_force = (set_vect_fn)addr(PyTuple_GET_ITEM(fns, 4));
    self->set_torque = (set_double_fn)addr(PyTuple_GET_ITEM(fns, 5));
    self->space_step = (step_fn)addr(PyTuple_GET_ITEM(fns, 6));
    self->body = addr(body);
    self->space = addr(space);
    if (PyErr_Occurred()) return -1;
    if (read_wheel(left, &self->left) || read_wheel(right, &self->right)) return -1;
    self->counts_per_rad = counts_per_rad;
    for (int w = 0; w < 2; w++) {
        Py_ssize_t np = PyTuple_GET_SIZE(poles[w]);
        if (np > MAX_POLES) {
            PyErr_SetString(PyExc_ValueError, "poles: at most 4096 edges a motor turn");
            return -1;
        }
        self->n_poles[w] = (int)np;
        for (Py_ssize_t i = 0; i < np; i++) {
            self->poles[w][i] = PyFloat_AsDouble(PyTuple_GET_ITEM(poles[w], i));
            if (self->poles[w][i] == -1.0 && PyErr_Occurred()) return -1;
        }
    }
    self->adc_max = adc_max;
    if (adc_max >= 0 && adc_max < MAX_COUNTS) {
        self->counts = PyTuple_New(adc_max + 1);
        if (self->counts == NULL) return -1;
        for (long v = 0; v <= adc_max; v++) {
            PyObject *o = PyLong_FromLong(v);
            if (o == NULL) return -1;
            PyTuple_SET_ITEM(self->counts, v, o);
        }
    }
    if (PyObject_GetBuffer(pix, &self->pixels, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) return -1;
    self->has_pixels = 1;
    if (self->pixels.itemsize != 4 || self->pixels.len != self->rows * self->cols * 4) {
        PyErr_SetString(PyExc_ValueError, "pixels: rows x cols float32");
        return -1;
    }
    Py_ssize_t n = PyTuple_GET_SIZE(sensors);
    if (n < 1 || n > MAX_SENSORS) {
        PyErr_SetString(PyExc_ValueError, "sensors: 1..64 (lateral, forward, a, b) tuples");
        return -1;
    }
    self->n_sensors = (int)n;
    for (Py_ssize_t i = 0; i < n; i++) {
        if (!PyArg_ParseTuple(PyTuple_GET_ITEM(sensors, i), "dddd", &self->lat[i], &self->fwd[i],
                              &self->a[i], &self->b[i]))
            return -1;
    }
    Py_INCREF(refill);
    self->refill = refill;
    Py_INCREF(keep);
    self->keep = keep;
    self->noise_i = 0;
    self->ready = 1;
    return 0;
}

static int check_ready(TickCore *self) {
    if (!self->ready) {
        PyErr_SetString(PyExc_RuntimeError, "TickCore was not initialised");
        return -1;
    }
    return 0;
}

static void TickCore_dealloc(TickCore *self) {
    release_state(self);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

/* motors.py WheelMotor._held */
static inline double held(const Wheel *m, double free, double inv) {
    double w = free * inv;
    double d = m->c_fric * inv;
    if (w > d) return w - d;
    if (w < -d) return w + d;
    return 0.0;
}

/* motors.py WheelMotor._step_imperfect */
static void wheel_step_imperfect(Wheel *m, double duty, double u, double v, double *f_long_out,
                                 double *f_lat_out) {
    double w0 = m->omega;
    double drive = w0 + m->c_duty * duty;
    double k_long, k_lat, c_u, inv_grip;
    if (m->ratio) {
        double speed = fabs(u);
        double denom = speed > m->v_floor ? speed : m->v_floor;
        k_long = m->c_slip / denom;
        k_lat = m->c_corner / denom;
        c_u = m->c_force * k_long;
        inv_grip = 1.0 / (1.0 + m->a_damp + m->a_r2 * k_long);
    } else {
        k_long = m->k_long;
        k_lat = m->k_lat;
        c_u = m->c_u;
        inv_grip = m->inv_grip;
    }
    double w = held(m, drive + c_u * u, inv_grip);
    double f_long = k_long * (w * m->r - u);
    double f_lat = -k_lat * v;
    double ex = f_long / m->fx_max;
    double ey = f_lat / m->fy_max;
    double e2 = ex * ex + ey * ey;
    if (e2 > 1.0) {
        double scale = 1.0 / sqrt(e2);
        f_long *= scale;
        f_lat *= scale;
        w = held(m, drive - m->c_force * f_long, m->inv_skid);
    }
    double half = m->half_play;
    if (half > 0 && !((m->gap >= half && f_long >= 0) || (m->gap <= -half && f_long <= 0))) {
        w = held(m, drive, m->inv_skid);
        f_long = 0.0;
        f_lat = -k_lat * v;
        if (f_lat > m->fy_max)
            f_lat = m->fy_max;
        else if (f_lat < -m->fy_max)
            f_lat = -m->fy_max;
        double gap = m->gap + (w - u / m->r) * m->dt;
        m->gap = gap > half ? half : (gap < -half ? -half : gap);
    }
    m->omega = w;
    m->angle += w * m->dt;
    *f_long_out = f_long;
    *f_lat_out = f_lat;
}

/* motors.py WheelMotor.step */
static inline void wheel_step(Wheel *m, double duty, double u, double v, double *f_long_out,
                              double *f_lat_out) {
    if (m->extra) {
        wheel_step_imperfect(m, duty, u, v, f_long_out, f_lat_out);
        return;
    }
    double w0 = m->omega;
    double drive = w0 + m->c_duty * duty;
    double w = (drive + m->c_u * u) * m->inv_grip;
    double f_long = m->k_long * (w * m->r - u);
    double f_lat = -m->k_lat * v;
    double f2 = f_long * f_long + f_lat * f_lat;
    if (f2 > m->f_max2) {
        double scale = m->f_max / sqrt(f2);
        f_long *= scale;
        f_lat *= scale;
        w = (drive - m->c_force * f_long) * m->inv_skid;
    }
    m->omega = w;
    m->angle += w * m->dt;
    *f_long_out = f_long;
    *f_lat_out = f_lat;
}

/* world.py World.advance */
static PyObject *TickCore_advance(TickCore *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 3) {
        PyErr_SetString(PyExc_TypeError, "advance(n_steps, left_duty, right_duty)");
        return NULL;
    }
    if (check_ready(self) < 0) return NULL;
    long n = PyLong_AsLong(args[0]);
    double dl = PyFloat_AsDouble(args[1]);
    double dr = PyFloat_AsDouble(args[2]);
    if (PyErr_Occurred()) return NULL;
    void *b = self->body;
    double hb = self->hb, k2 = self->k2, k_yaw = self->k_yaw, dt = self->dt;
    for (long i = 0; i < n; i++) {
        cpVect vel = self->get_vel(b);
        double vx = vel.x, vy = vel.y;
        double angle = self->get_angle(b);
        double w = self->get_omega(b);
        double c = cos(angle), s = sin(angle);
        double u = vx * c + vy * s;
        double v = vy * c - vx * s;
        double fl, ll, fr, lr;
        wheel_step(&self->left, dl, u - w * hb, v, &fl, &ll);
        wheel_step(&self->right, dr, u + w * hb, v, &fr, &lr);
        double fx_b = fl + fr - k2 * u;
        double fy_b = ll + lr - k2 * v;
        cpVect f = {fx_b * c - fy_b * s, fx_b * s + fy_b * c};
        self->set_force(b, f);
        self->set_torque(b, hb * (fr - fl) - k_yaw * w);
        self->space_step(self->space, dt);
    }
    Py_RETURN_NONE;
}

static int next_noise(TickCore *self, Py_ssize_t n) {
    if (self->has_noise && self->noise_i + n <= self->noise.len / (Py_ssize_t)sizeof(double))
        return 0;
    PyObject *block = PyObject_CallNoArgs(self->refill);
    if (block == NULL) return -1;
    Py_buffer view;
    if (PyObject_GetBuffer(block, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0) {
        Py_DECREF(block);
        return -1;
    }
    if (view.itemsize != 8 || view.format == NULL || view.format[0] != 'd' ||
        view.len / 8 < n) {
        PyBuffer_Release(&view);
        Py_DECREF(block);
        PyErr_SetString(PyExc_ValueError, "noise: a float64 block of at least one reading");
        return -1;
    }
    /* The new block is good: only now let go of the old one. */
    if (self->has_noise) PyBuffer_Release(&self->noise);
    Py_XDECREF(self->noise_obj);
    self->noise = view;
    self->noise_obj = block;
    self->has_noise = 1;
    self->noise_i = 0;
    return 0;
}

/* ir_array.py IRArray.reflectance */
static double reflectance(TickCore *self, double x_m, double y_m) {
    const float *px = (const float *)self->pixels.buf;
    Py_ssize_t cols = self->cols;
    double col = (x_m - self->x0) * self->inv_res - 0.5;
    double row = (self->y1 - y_m) * self->inv_res - 0.5;
    double c0 = floor(col);
    double r0 = floor(row);
    if (c0 < 0 || r0 < 0 || c0 + 1 >= (double)self->cols || r0 + 1 >= (double)self->rows)
        return self->floor_reflectance;
    double fc = col - c0, fr = row - r0;
    Py_ssize_t i = (Py_ssize_t)r0 * cols + (Py_ssize_t)c0;
    double p0 = px[i], p1 = px[i + 1], p2 = px[i + cols], p3 = px[i + cols + 1];
    double top = p0 + (p1 - p0) * fc;
    double bottom = p2 + (p3 - p2) * fc;
    return top + (bottom - top) * fr;
}

static inline long clamp_count(double x, long top) {
    long v = (long)x;
    return v < 0 ? 0 : (v > top ? top : v);
}

/* encoders.py Encoder.counts */
static double encoder_count(const TickCore *self, int wheel, double angle) {
    double x = angle * self->counts_per_rad;
    double n = floor(x);
    int p = self->n_poles[wheel];
    if (p == 0) return n;
    const double *e = self->poles[wheel];
    long long ni = (long long)n;
    int k1 = (int)(((ni + 1) % p + p) % p);
    if (n + 1 + e[k1] <= x) return n + 1;
    int k0 = (int)((ni % p + p) % p);
    if (n + e[k0] <= x) return n;
    return n - 1;
}

/* ir_array.py IRArray._edge */
static int near_edge(TickCore *self, double col_f, double row_f, double dcol, double drow) {
    double reach = self->half_span;
    double ca = col_f - reach * dcol, cb = col_f + reach * dcol;
    double ra = row_f - reach * drow, rb = row_f + reach * drow;
    if ((ca < cb ? ca : cb) < 1 || (ra < rb ? ra : rb) < 1 ||
        (ca > cb ? ca : cb) > (double)(self->cols - 2) ||
        (ra > rb ? ra : rb) > (double)(self->rows - 2))
        return 1;
    if (self->board_reach > 0) {
        double r = self->board_reach * self->inv_res;
        return col_f - r < 1 || row_f - r < 1 || col_f + r > (double)(self->cols - 2) ||
               row_f + r > (double)(self->rows - 2);
    }
    return 0;
}

/* world.py World.sense: pose, encoder counts, IRArray.read. Sets x, y, heading and new
 * references to the IR counts' tuple and the two counts; -1 with an exception set. */
static int sense_values(TickCore *self, double *x_out, double *y_out, double *h_out,
                        PyObject **ir_out, PyObject **lc_out, PyObject **rc_out) {
    void *b = self->body;
    cpVect p = self->get_pos(b);
    double x = p.x, y = p.y, heading = self->get_angle(b);
    if (!isfinite(x) || !isfinite(y) || !isfinite(heading)) {
        PyErr_SetString(PyExc_ValueError, "the robot's pose is not finite");
        return -1;
    }
    int n = self->n_sensors;
    Py_ssize_t per = self->rc ? 2 * n : n;
    if (next_noise(self, per) < 0) return -1;
    const double *noise = (const double *)self->noise.buf;
    Py_ssize_t k = self->noise_i;
    self->noise_i = k + per;
    double c = cos(heading), s = sin(heading);
    double inv = self->inv_res;
    double col_f = (x + self->forward * c - self->x0) * inv - 0.5;
    double row_f = (self->y1 - y - self->forward * s) * inv - 0.5;
    double dcol = -s * inv, drow = -c * inv;
    long top = self->adc_max;
    double refl[MAX_SENSORS];
    if (near_edge(self, col_f, row_f, dcol, drow)) {
        for (int i = 0; i < n; i++) {
            double fx = x + self->fwd[i] * c, fy = y + self->fwd[i] * s;
            double lat = self->lat[i];
            refl[i] = reflectance(self, fx - lat * s, fy + lat * c);
        }
    } else {
        const float *px = (const float *)self->pixels.buf;
        Py_ssize_t cols = self->cols;
        int board = self->board_reach > 0;
        for (int i = 0; i < n; i++) {
            if (board) {
                col_f = (x + self->fwd[i] * c - self->x0) * inv - 0.5;
                row_f = (self->y1 - y - self->fwd[i] * s) * inv - 0.5;
            }
            double lat = self->lat[i];
            double col = col_f + lat * dcol;
            double row = row_f + lat * drow;
            Py_ssize_t c0 = (Py_ssize_t)col, r0 = (Py_ssize_t)row;
            double fc = col - (double)c0;
            Py_ssize_t j = r0 * cols + c0;
            double a0 = px[j], b0 = px[j + cols], a1 = px[j + 1], b1 = px[j + cols + 1];
            double t = a0 + (a1 - a0) * fc;
            refl[i] = t + (b0 + (b1 - b0) * fc - t) * (row - (double)r0);
        }
    }
    PyObject *ir = PyTuple_New(n);
    if (ir == NULL) return -1;
    for (int i = 0; i < n; i++) {
        long v;
        if (self->rc) {
            v = clamp_count(
                self->b[i] + self->a[i] / (refl[i] + self->dark + noise[k + 1]) + noise[k] + 0.5,
                top);
            k += 2;
        } else {
            v = clamp_count(self->b[i] - self->a[i] * refl[i] + noise[k] + 0.5, top);
            k++;
        }
        PyObject *o;
        if (self->counts != NULL) { /* 0 <= v <= adc_max: clamp_count's */
            o = PyTuple_GET_ITEM(self->counts, v);
            Py_INCREF(o);
        } else {
            o = PyLong_FromLong(v);
            if (o == NULL) {
                Py_DECREF(ir);
                return -1;
            }
        }
        PyTuple_SET_ITEM(ir, i, o);
    }
    double cl = encoder_count(self, 0, self->left.angle);
    double cr = encoder_count(self, 1, self->right.angle);
    PyObject *lc = PyLong_FromDouble(cl), *rc = PyLong_FromDouble(cr);
    if (lc == NULL || rc == NULL) {
        Py_XDECREF(lc);
        Py_XDECREF(rc);
        Py_DECREF(ir);
        return -1;
    }
    *x_out = x;
    *y_out = y;
    *h_out = heading;
    *ir_out = ir;
    *lc_out = lc;
    *rc_out = rc;
    return 0;
}

static PyObject *TickCore_sense(TickCore *self, PyObject *unused) {
    if (check_ready(self) < 0) return NULL;
    double x, y, heading;
    PyObject *ir, *lc, *rc;
    if (sense_values(self, &x, &y, &heading, &ir, &lc, &rc) < 0) return NULL;
    return Py_BuildValue("(dddNNN)", x, y, heading, lc, rc, ir);
}

/* (x, y, heading, last): a 4-tuple made directly (Py_BuildValue parses its format string
 * each call: a thousand instructions a tick). Steals ``last``. */
static PyObject *pose_and(double x, double y, double heading, PyObject *last) {
    PyObject *out = PyTuple_New(4);
    PyObject *px = PyFloat_FromDouble(x), *py = PyFloat_FromDouble(y);
    PyObject *ph = PyFloat_FromDouble(heading);
    if (out == NULL || px == NULL || py == NULL || ph == NULL) {
        Py_XDECREF(out);
        Py_XDECREF(px);
        Py_XDECREF(py);
        Py_XDECREF(ph);
        Py_DECREF(last);
        return NULL;
    }
    PyTuple_SET_ITEM(out, 0, px);
    PyTuple_SET_ITEM(out, 1, py);
    PyTuple_SET_ITEM(out, 2, ph);
    PyTuple_SET_ITEM(out, 3, last);
    return out;
}

/* (x_m, y_m, heading_rad, Frame(t_s, ir, left_counts, right_counts, button)): the Frame
 * made as tuple.__new__ makes a tuple subclass's (tp_alloc, then the items). */
static PyObject *sense_frame(TickCore *self, PyObject *t_s, PyObject *button) {
    if (self->frame_type == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "set_frame_type(Frame) first");
        return NULL;
    }
    double x, y, heading;
    PyObject *ir, *lc, *rc;
    if (sense_values(self, &x, &y, &heading, &ir, &lc, &rc) < 0) return NULL;
    PyObject *frame = self->frame_type->tp_alloc(self->frame_type, 5);
    if (frame == NULL) {
        Py_DECREF(ir);
        Py_DECREF(lc);
        Py_DECREF(rc);
        return NULL;
    }
    Py_INCREF(t_s);
    Py_INCREF(button);
    PyTuple_SET_ITEM(frame, 0, t_s);
    PyTuple_SET_ITEM(frame, 1, ir);
    PyTuple_SET_ITEM(frame, 2, lc);
    PyTuple_SET_ITEM(frame, 3, rc);
    PyTuple_SET_ITEM(frame, 4, button);
    return pose_and(x, y, heading, frame);
}

static int check_frame_args(PyObject *t_s, PyObject *button) {
    if (!PyFloat_CheckExact(t_s) || !PyBool_Check(button)) {
        PyErr_SetString(PyExc_TypeError, "t_s: a float, button: True or False");
        return -1;
    }
    return 0;
}

static PyObject *TickCore_frame(TickCore *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 2) {
        PyErr_SetString(PyExc_TypeError, "frame(t_s, button)");
        return NULL;
    }
    if (check_ready(self) < 0 || check_frame_args(args[0], args[1]) < 0) return NULL;
    return sense_frame(self, args[0], args[1]);
}

/* advance(n_steps, left_duty, right_duty), then frame(t_s, button): the loop's one call. */
static PyObject *TickCore_tick(TickCore *self, PyObject *const *args, Py_ssize_t nargs) {
    if (nargs != 5) {
        PyErr_SetString(PyExc_TypeError, "tick(n_steps, left_duty, right_duty, t_s, button)");
        return NULL;
    }
    if (check_frame_args(args[3], args[4]) < 0) return NULL;
    PyObject *none = TickCore_advance(self, args, 3);
    if (none == NULL) return NULL;
    Py_DECREF(none);
    return sense_frame(self, args[3], args[4]);
}

static PyObject *TickCore_set_frame_type(TickCore *self, PyObject *type) {
    /* A tuple subclass without instance members (a namedtuple): its instances are tuples. */
    if (!PyType_Check(type) || !PyType_IsSubtype((PyTypeObject *)type, &PyTuple_Type) ||
        ((PyTypeObject *)type)->tp_basicsize != PyTuple_Type.tp_basicsize ||
        ((PyTypeObject *)type)->tp_itemsize != PyTuple_Type.tp_itemsize ||
        ((PyTypeObject *)type)->tp_dictoffset != 0) {
        PyErr_SetString(PyExc_TypeError, "set_frame_type: a namedtuple class");
        return NULL;
    }
    Py_INCREF(type);
    Py_XSETREF(self->frame_type, (PyTypeObject *)type);
    Py_RETURN_NONE;
}

static PyObject *TickCore_wheels(TickCore *self, PyObject *unused) {
    if (check_ready(self) < 0) return NULL;
    return Py_BuildValue("(dddd)", self->left.omega, self->left.angle, self->right.omega,
                         self->right.angle);
}

static PyObject *TickCore_set_wheels(TickCore *self, PyObject *args) {
    if (!PyArg_ParseTuple(args, "dddd", &self->left.omega, &self->left.angle, &self->right.omega,
                          &self->right.angle))
        return NULL;
    Py_RETURN_NONE;
}

static PyMethodDef TickCore_methods[] = {
    {"advance", (PyCFunction)(void (*)(void))TickCore_advance, METH_FASTCALL,
     "advance(n_steps, left_duty, right_duty): n fixed physics steps with these duties"},
    {"sense", (PyCFunction)TickCore_sense, METH_NOARGS,
     "sense() -> (x_m, y_m, heading_rad, left_counts, right_counts, ir_counts)"},
    {"frame", (PyCFunction)(void (*)(void))TickCore_frame, METH_FASTCALL,
     "frame(t_s, button) -> (x_m, y_m, heading_rad, Frame)"},
    {"tick", (PyCFunction)(void (*)(void))TickCore_tick, METH_FASTCALL,
     "tick(n_steps, left_duty, right_duty, t_s, button): advance, then frame(t_s, button)"},
    {"set_frame_type", (PyCFunction)TickCore_set_frame_type, METH_O,
     "set_frame_type(Frame): the namedtuple frame() and tick() make"},
    {"wheels", (PyCFunction)TickCore_wheels, METH_NOARGS,
     "wheels() -> (left omega_radps, left angle_rad, right omega_radps, right angle_rad)"},
    {"set_wheels", (PyCFunction)TickCore_set_wheels, METH_VARARGS,
     "set_wheels(left_omega, left_angle, right_omega, right_angle)"},
    {NULL, NULL, 0, NULL},
};

static PyTypeObject TickCoreType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "linefollow_sim.robot._tickcore.TickCore",
    .tp_basicsize = sizeof(TickCore),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "One robot's physics substeps, encoders and IR array in C (see world.py).",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)TickCore_init,
    .tp_dealloc = (destructor)TickCore_dealloc,
    .tp_methods = TickCore_methods,
};

static struct PyModuleDef tickcore_module = {
    PyModuleDef_HEAD_INIT, "_tickcore",
    "The compiled tick core (optional; world.py falls back to pure Python without it).", -1,
    NULL,
};

PyMODINIT_FUNC PyInit__tickcore(void) {
    if (PyType_Ready(&TickCoreType) < 0) return NULL;
    PyObject *m = PyModule_Create(&tickcore_module);
    if (m == NULL) return NULL;
    Py_INCREF(&TickCoreType);
    if (PyModule_AddObject(m, "TickCore", (PyObject *)&TickCoreType) < 0) {
        Py_DECREF(&TickCoreType);
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
