/*  eos_terms.c: term conversion for the lean bridge (eos_bridge/lean.py and
    eos_bridge/rare.py), as a CPython extension module (eos_bridge._eos_terms).

    It converts terms and nothing else: Prolog arguments into Python floats, and
    Python numbers, strings and lists into the result terms.  No geometry and no
    control live here; the numbers come from eos_bridge/sim.py, and every test of
    a value (a finger number, a radius, ...) stays in Python.  The callbacks of
    lean.py and rare.py call these functions directly (no ctypes marshalling).

    It is also the foreign predicates' entry (register, at the end): the C
    function Prolog calls holds the GIL, hands the term handle (or, with an
    in_spec, the arguments read as above) to the Python body, unifies the leaves
    the body returns, and turns a Python exception into a Prolog one through
    foreign._raise_in_prolog: what a ctypes callback does (lean._wrap, the tested
    fallback), without ctypes' marshalling.  Which body runs, and what it
    answers, is decided in Python.

    The PL_* symbols are resolved when the module is imported, against the
    libswipl that pyswip loaded with RTLD_GLOBAL (lean.py imports it only after
    eos_bridge.foreign); the functions are called from inside foreign predicates
    (the GIL is held, the term handles are the predicate's).

    `make setup` builds it when a C compiler and Python's headers are present;
    without it, lean.py and rare.py do the same conversions through ctypes alone
    (tests/test_lean.py and tests/test_rare.py run both paths).
*/

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <SWI-Prolog.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

/* bump when a function changes: lean.py checks it, so that an old build is not used */
#define EOS_TERMS_VERSION 3

/* The atom of a Python str: lean.py passes foreign._atom_cache (str -> handle) and
   foreign._atom (which registers a new one and fills the cache), so that both paths
   share the handles.  An int is taken as a handle. */
static PyObject *atom_cache = NULL;
static PyObject *atom_function = NULL;

static int
atom_of(PyObject *o, atom_t *out)
{ if ( PyUnicode_Check(o) )
  { PyObject *h = atom_cache ? PyDict_GetItemWithError(atom_cache, o) : NULL;
    if ( !h )
    { if ( PyErr_Occurred() )
        return 0;
      if ( !atom_function )
      { PyErr_SetString(PyExc_RuntimeError, "eos_terms: init() was not called");
        return 0;
      }
      PyObject *r = PyObject_CallOneArg(atom_function, o);
      if ( !r )
        return 0;
      size_t v = PyLong_AsSize_t(r);
      Py_DECREF(r);
      if ( v == (size_t)-1 && PyErr_Occurred() )
        return 0;
      *out = (atom_t)v;
      return 1;
    }
    size_t v = PyLong_AsSize_t(h);
    if ( v == (size_t)-1 && PyErr_Occurred() )
      return 0;
    *out = (atom_t)v;
    return 1;
  }
  size_t v = PyLong_AsSize_t(o);
  if ( v == (size_t)-1 && PyErr_Occurred() )
    return 0;
  *out = (atom_t)v;
  return 1;
}

static int
term_arg(PyObject *o, term_t *out)
{ long long v = PyLong_AsLongLong(o);
  if ( v == -1 && PyErr_Occurred() )
    return 0;
  *out = (term_t)v;
  return 1;
}

static int
double_of(PyObject *o, double *out)
{ double v = PyFloat_AsDouble(o);
  if ( v == -1.0 && PyErr_Occurred() )
    return 0;
  *out = v;
  return 1;
}

static int
check_nargs(Py_ssize_t nargs, Py_ssize_t want, const char *name)
{ if ( nargs != want )
  { PyErr_Format(PyExc_TypeError, "%s() takes %zd arguments (%zd given)", name, want, nargs);
    return 0;
  }
  return 1;
}

/* init(atom_cache, atom_function) */
static PyObject *
eos_init(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ if ( !check_nargs(nargs, 2, "init") )
    return NULL;
  if ( !PyDict_Check(args[0]) || !PyCallable_Check(args[1]) )
  { PyErr_SetString(PyExc_TypeError, "init(dict, callable)");
    return NULL;
  }
  Py_XSETREF(atom_cache, Py_NewRef(args[0]));
  Py_XSETREF(atom_function, Py_NewRef(args[1]));
  Py_RETURN_NONE;
}

/* ------------------------------------------------------------------------------ */
/* Reading */

/* get_floats(t0, n): the n arguments at t0, t0+1, ... as a tuple of floats
   (integers converted), or the 1-based position (an int) of the first argument
   that is not a number. */
static PyObject *
eos_get_floats(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ term_t t0;
  if ( !check_nargs(nargs, 2, "get_floats") || !term_arg(args[0], &t0) )
    return NULL;
  Py_ssize_t n = PyLong_AsSsize_t(args[1]);
  if ( n < 0 )
  { if ( !PyErr_Occurred() )
      PyErr_SetString(PyExc_ValueError, "get_floats: n < 0");
    return NULL;
  }
  PyObject *out = PyTuple_New(n);
  if ( !out )
    return NULL;
  for(Py_ssize_t i = 0; i < n; i++)
  { double v;
    if ( !PL_get_float(t0+i, &v) )
    { Py_DECREF(out);
      return PyLong_FromSsize_t(i+1);
    }
    PyObject *f = PyFloat_FromDouble(v);
    if ( !f )
    { Py_DECREF(out);
      return NULL;
    }
    PyTuple_SET_ITEM(out, i, f);
  }
  return out;
}

/* the proper list at t of exactly n numbers into out[n]; FALSE if it is not one */
static int
get_float_list(term_t t, int n, double *out, term_t head, term_t tail)
{ if ( !PL_put_term(tail, t) )
    return FALSE;
  for(int k = 0; k < n; k++)
  { if ( !PL_get_list(tail, head, tail) || !PL_get_float(head, &out[k]) )
      return FALSE;
  }
  return PL_get_nil(tail);
}

/* the list at t of exactly rows lists of exactly n numbers into out[rows*n] */
static int
get_float_rows(term_t t, int rows, int n, double *out)
{ term_t row = PL_new_term_ref();
  term_t rest = PL_copy_term_ref(t);
  term_t head = PL_new_term_ref();
  term_t tail = PL_new_term_ref();

  for(int r = 0; r < rows; r++)
  { if ( !PL_get_list(rest, row, rest) || !get_float_list(row, n, &out[r*n], head, tail) )
      return FALSE;
  }
  return PL_get_nil(rest);
}

#define ARGS_MAX 64

/* a tuple of n floats, or NULL */
static PyObject *
float_tuple(const double *v, int n)
{ PyObject *out = PyTuple_New(n);
  if ( !out )
    return NULL;
  for(int i = 0; i < n; i++)
  { PyObject *f = PyFloat_FromDouble(v[i]);
    if ( !f )
    { Py_DECREF(out);
      return NULL;
    }
    PyTuple_SET_ITEM(out, i, f);
  }
  return out;
}

static PyObject *
finite_tuple(const double *v, int k)
{ for(int i = 0; i < k; i++)
  { if ( !isfinite(v[i]) )
      Py_RETURN_NONE;
  }
  return float_tuple(v, k);
}

/* get_args(t0, spec): the arguments at t0, t0+1, ... as spec (bytes) says, one
   character each: 'p' a list of exactly 3 numbers (3 floats), 'P' a list of
   exactly 3 such lists (9 floats), 'f' a number (1 float), 'i' an integer within
   +-2^53 (1 float, exact), 'a' an atom (its handle as 1 float, exact: handles
   below 2^53 only), '-' skipped; as one tuple of finite floats, or None if one
   argument is not of its form or a number is not finite. */
static PyObject *
eos_get_args(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ term_t t0;
  double out[ARGS_MAX];
  int k = 0;
  if ( !check_nargs(nargs, 2, "get_args") || !term_arg(args[0], &t0) )
    return NULL;
  if ( !PyBytes_Check(args[1]) )
  { PyErr_SetString(PyExc_TypeError, "get_args: spec must be bytes");
    return NULL;
  }
  const char *spec = PyBytes_AS_STRING(args[1]);
  term_t head = PL_new_term_ref();
  term_t tail = PL_new_term_ref();

  for(int a = 0; spec[a]; a++)
  { if ( k + 9 > ARGS_MAX )
    { PyErr_SetString(PyExc_ValueError, "get_args: spec too long");
      return NULL;
    }
    switch(spec[a])
    { case 'p':
        if ( !get_float_list(t0+a, 3, &out[k], head, tail) )
          Py_RETURN_NONE;
        k += 3;
        break;
      case 'P':
        if ( !get_float_rows(t0+a, 3, 3, &out[k]) )
          Py_RETURN_NONE;
        k += 9;
        break;
      case 'f':
        if ( !PL_get_float(t0+a, &out[k++]) )
          Py_RETURN_NONE;
        break;
      case 'a':
      { atom_t atom;
        if ( !PL_get_atom(t0+a, &atom) || atom > ((atom_t)1 << 53) )
          Py_RETURN_NONE;
        out[k++] = (double)atom;
        break;
      }
      case 'i':
      { int64_t v;
        if ( !PL_get_int64(t0+a, &v) || v > 9007199254740992LL || v < -9007199254740992LL )
          Py_RETURN_NONE;
        out[k++] = (double)v;
        break;
      }
      default:
        break;
    }
  }
  return finite_tuple(out, k);
}

/* The key of a term, its serialised form (PL_record_external): the same term gives
   the same bytes and two different terms different bytes.  (Walking the term and
   writing its lists, atoms and numbers out costs as much in the PL_* calls; tried.)
   A new reference, or None if it cannot be made. */
static PyObject *
term_key(term_t t)
{ size_t len;
  char *rec = PL_record_external(t, &len);
  if ( !rec )
    Py_RETURN_NONE;
  PyObject *out = PyBytes_FromStringAndSize(rec, (Py_ssize_t)len);
  PL_erase_external(rec);
  return out;
}

/* record_key(t): the key of the term at t (term_key) as bytes, or None if it has
   none. */
static PyObject *
eos_record_key(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ term_t t;
  if ( !check_nargs(nargs, 1, "record_key") || !term_arg(args[0], &t) )
    return NULL;
  return term_key(t);
}

/* ------------------------------------------------------------------------------ */
/* Writing */

/* [X, Y, Z] at point from a Python sequence of 3 numbers */
static int
put_point(term_t point, term_t x, PyObject *seq)
{ PyObject *fast = PySequence_Fast(seq, "a point must be a sequence");
  if ( !fast )
    return -1;
  if ( PySequence_Fast_GET_SIZE(fast) != 3 )
  { Py_DECREF(fast);
    PyErr_SetString(PyExc_ValueError, "a point must have 3 coordinates");
    return -1;
  }
  PyObject **items = PySequence_Fast_ITEMS(fast);
  double v[3];
  for(int k = 0; k < 3; k++)
  { if ( !double_of(items[k], &v[k]) )
    { Py_DECREF(fast);
      return -1;
    }
  }
  Py_DECREF(fast);
  PL_put_nil(point);
  for(int k = 2; k >= 0; k--)
  { if ( !PL_put_float(x, v[k]) || !PL_cons_list(point, x, point) )
      return FALSE;
  }
  return TRUE;
}

/* [[Kind, [X, Y, Z]], ...] at list from a Python sequence of (kind, point) */
static int
put_contacts(term_t list, PyObject *contacts, term_t pair, term_t point, term_t x)
{ PyObject *fast = PySequence_Fast(contacts, "contacts must be a sequence");
  if ( !fast )
    return -1;
  Py_ssize_t n = PySequence_Fast_GET_SIZE(fast);
  PyObject **items = PySequence_Fast_ITEMS(fast);
  int rc = TRUE;
  PL_put_nil(list);
  for(Py_ssize_t i = n-1; i >= 0 && rc == TRUE; i--)
  { PyObject *c = items[i];
    atom_t kind;
    if ( !PyTuple_Check(c) && !PyList_Check(c) )
    { PyErr_SetString(PyExc_TypeError, "a contact must be a (kind, point) pair");
      rc = -1;
      break;
    }
    if ( PySequence_Fast_GET_SIZE(c) != 2 )
    { PyErr_SetString(PyExc_ValueError, "a contact must be a (kind, point) pair");
      rc = -1;
      break;
    }
    PyObject **kp = PySequence_Fast_ITEMS(c);
    if ( !atom_of(kp[0], &kind) )
    { rc = -1;
      break;
    }
    rc = put_point(point, x, kp[1]);
    if ( rc != TRUE )
      break;
    PL_put_nil(pair);
    if ( !PL_cons_list(pair, point, pair) ||
         !PL_put_atom(x, kind) ||
         !PL_cons_list(pair, x, pair) ||
         !PL_cons_list(list, pair, list) )
      rc = FALSE;
  }
  Py_DECREF(fast);
  return rc;
}

/* unify_finger(t, joints, links, tip): unify the five outputs of finger_cycle/15
   at t (Joints, Link1, Link2, Link3, Tip) with joints (4 points), links (3
   sequences of (kind, point)) and tip (an int).  Returns 1 or 0 as PL_unify. */
static PyObject *
eos_unify_finger(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ term_t t;
  if ( !check_nargs(nargs, 4, "unify_finger") || !term_arg(args[0], &t) )
    return NULL;
  long long tip = PyLong_AsLongLong(args[3]);
  if ( tip == -1 && PyErr_Occurred() )
    return NULL;
  term_t list = PL_new_term_ref();
  term_t point = PL_new_term_ref();
  term_t pair = PL_new_term_ref();
  term_t x = PL_new_term_ref();
  int rc;

  PyObject *joints = PySequence_Fast(args[1], "joints must be a sequence");
  if ( !joints )
    return NULL;
  if ( PySequence_Fast_GET_SIZE(joints) != 4 )
  { Py_DECREF(joints);
    PyErr_SetString(PyExc_ValueError, "joints must be 4 points");
    return NULL;
  }
  PyObject **j = PySequence_Fast_ITEMS(joints);
  PL_put_nil(list);
  rc = TRUE;
  for(int i = 3; i >= 0 && rc == TRUE; i--)
  { rc = put_point(point, x, j[i]);
    if ( rc == TRUE && !PL_cons_list(list, point, list) )
      rc = FALSE;
  }
  Py_DECREF(joints);
  if ( rc < 0 )
    return NULL;
  if ( !rc || !PL_unify(t, list) )
    return PyLong_FromLong(0);

  PyObject *links = PySequence_Fast(args[2], "links must be a sequence");
  if ( !links )
    return NULL;
  if ( PySequence_Fast_GET_SIZE(links) != 3 )
  { Py_DECREF(links);
    PyErr_SetString(PyExc_ValueError, "links must be 3 lists of contacts");
    return NULL;
  }
  PyObject **l = PySequence_Fast_ITEMS(links);
  for(int i = 0; i < 3 && rc == TRUE; i++)
  { rc = put_contacts(list, l[i], pair, point, x);
    if ( rc == TRUE && !PL_unify(t+1+i, list) )
      rc = FALSE;
  }
  Py_DECREF(links);
  if ( rc < 0 )
    return NULL;
  return PyLong_FromLong(rc && PL_unify_int64(t+4, (int64_t)tip));
}

/* unify_spec(t, spec, *items): unify the term at t with the term that spec (bytes)
   describes, its leaves taken in order from items: 'f' a float (a number), 'i' an
   integer (an int), 'a' an atom (a str, or an atom handle), '[' items ']' a proper
   list of the items, 'c(' items ')' a compound whose name is the next item (an
   atom, before its arguments) and whose arguments are the items.  The term is
   built with PL_put_* and PL_cons_* and unified once.  Returns 1 or 0 as PL_unify
   (0 also for a term too deep); raises for a malformed spec or wrong items. */
#define SPEC_MAX_ITEMS 64

static const char *
skip_item(const char *s)
{ switch(*s)
  { case 'f': case 'i': case 'a':
      return s+1;
    case '[':
    case 'c':
    { char close = (*s == '[') ? ']' : ')';
      if ( *s == 'c' && s[1] != '(' )
        return NULL;
      s += (*s == 'c') ? 2 : 1;
      while ( *s && *s != close )
      { s = skip_item(s);
        if ( !s )
          return NULL;
      }
      return *s ? s+1 : NULL;
    }
    default:
      return NULL;
  }
}

typedef struct
{ PyObject *const *items;
  Py_ssize_t n;
  Py_ssize_t next;
} leaves;

static PyObject *
next_leaf(leaves *lv)
{ if ( lv->next >= lv->n )
  { PyErr_SetString(PyExc_ValueError, "unify_spec: too few items for the spec");
    return NULL;
  }
  return lv->items[lv->next++];
}

static void
bad_spec(void)
{ if ( !PyErr_Occurred() )
    PyErr_SetString(PyExc_ValueError, "unify_spec: malformed spec");
}

/* TRUE, FALSE (Prolog refused), or -1 (a Python exception is set) */
static int
put_item(term_t t, const char **s, leaves *lv)
{ switch(**s)
  { case 'f':
    { double v;
      PyObject *o = next_leaf(lv);
      (*s)++;
      if ( !o || !double_of(o, &v) )
        return -1;
      return PL_put_float(t, v);
    }
    case 'i':
    { PyObject *o = next_leaf(lv);
      (*s)++;
      if ( !o )
        return -1;
      long long v = PyLong_AsLongLong(o);
      if ( v == -1 && PyErr_Occurred() )
        return -1;
      return PL_put_int64(t, (int64_t)v);
    }
    case 'a':
    { atom_t a;
      PyObject *o = next_leaf(lv);
      (*s)++;
      if ( !o || !atom_of(o, &a) )
        return -1;
      PL_put_atom(t, a);
      return TRUE;
    }
    case '[':
    case 'c':
    { int compound = (**s == 'c');
      char close = compound ? ')' : ']';
      const char *p = *s + (compound ? 2 : 1);
      int n = 0;
      atom_t name = 0;
      if ( compound && (*s)[1] != '(' )
      { bad_spec();
        return -1;
      }
      while ( *p && *p != close )
      { p = skip_item(p);
        if ( !p )
        { bad_spec();
          return -1;
        }
        n++;
      }
      if ( !*p || n > SPEC_MAX_ITEMS )
      { bad_spec();
        return -1;
      }
      if ( compound )
      { PyObject *o = next_leaf(lv);
        if ( !o || !atom_of(o, &name) )
          return -1;
      }
      term_t items = n ? PL_new_term_refs(n) : 0;
      *s += compound ? 2 : 1;
      for(int i = 0; i < n; i++)
      { int rc = put_item(items+i, s, lv);
        if ( rc != TRUE )
          return rc;
      }
      (*s)++;
      if ( compound )
        return PL_cons_functor_v(t, PL_new_functor(name, n), items);
      PL_put_nil(t);
      for(int i = n-1; i >= 0; i--)
      { if ( !PL_cons_list(t, items+i, t) )
          return FALSE;
      }
      return TRUE;
    }
    default:
      bad_spec();
      return -1;
  }
}

static PyObject *
eos_unify_spec(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ term_t t;
  if ( nargs < 2 )
  { PyErr_SetString(PyExc_TypeError, "unify_spec(t, spec, *items)");
    return NULL;
  }
  if ( !term_arg(args[0], &t) )
    return NULL;
  if ( !PyBytes_Check(args[1]) )
  { PyErr_SetString(PyExc_TypeError, "unify_spec: spec must be bytes");
    return NULL;
  }
  const char *s = PyBytes_AS_STRING(args[1]);
  leaves lv = { args+2, nargs-2, 0 };
  term_t built = PL_new_term_ref();
  int rc = put_item(built, &s, &lv);
  if ( rc < 0 )
    return NULL;
  if ( rc == TRUE && (*s != '\0' || lv.next != lv.n) )
  { PyErr_SetString(PyExc_ValueError, "unify_spec: the items do not match the spec");
    return NULL;
  }
  return PyLong_FromLong(rc && PL_unify(t, built));
}

/* ------------------------------------------------------------------------------ */
/* The foreign predicates' entry: register(module, name, arity, body, generic)

   A predicate registered here is PL_FA_VARARGS; its C function (one of SLOTS
   slots) holds the GIL and calls body(t0) with the first term handle as an int,
   exactly as lean._wrap's ctypes callback does, without ctypes' marshalling:
   - a true answer (1) succeeds and a false one (0) fails;
   - None hands the call to generic(t0, t0+1, ..., t0+arity-1), when it is given
     (the generic bridge's callback, which answers 0 or 1 itself);
   - an exception (KeyboardInterrupt("interrupted") when foreign._INTERRUPT is
     set, as the ctypes callback raises it) is raised in Prolog by
     raise_error(name, arity, error), foreign._raise_in_prolog, and the call fails.
   Nothing else happens here: no argument is read and no value tested; the body
   does that (lean.py, rare.py).  Registering a name/arity again replaces its
   body in the same slot. */

typedef struct
{ PyObject *module;             /* str */
  PyObject *name;               /* str */
  int arity;
  PyObject *body;               /* callable of t0 */
  PyObject *generic;            /* callable of the arity handles, or NULL */
  PyObject *in_spec;            /* bytes, or NULL: body(t0) */
  PyObject *out_spec;           /* bytes (with in_spec) */
} slot;

#define SLOTS 32
static slot slots[SLOTS];
static int slots_used = 0;
static PyObject *raise_error = NULL;    /* foreign._raise_in_prolog */
static PyObject *interrupt_flag = NULL; /* foreign._INTERRUPT (a list: set when not empty) */
static PyObject *env_table = NULL;      /* dict: record_key bytes -> parsed objects */
static PyObject *env_parse = NULL;      /* callable of a term handle: the parsed objects */

/* the parsed objects of the environment term at t, recognised by its serialised
   form (as rare._shapes): a new reference, None if it cannot be serialised, NULL
   with an exception set if the parser raised */
static PyObject *
env_of(term_t t)
{ if ( !env_table || !env_parse )
  { PyErr_SetString(PyExc_RuntimeError, "eos_terms: environments() was not called");
    return NULL;
  }
  PyObject *key = term_key(t);
  if ( key == Py_None )
    return key;
  if ( !key )
    return NULL;
  PyObject *shapes = PyDict_GetItemWithError(env_table, key);
  if ( shapes )
  { Py_DECREF(key);
    return Py_NewRef(shapes);
  }
  if ( PyErr_Occurred() )
  { Py_DECREF(key);
    return NULL;
  }
  PyObject *h = PyLong_FromSize_t((size_t)t);
  shapes = h ? PyObject_CallOneArg(env_parse, h) : NULL;
  Py_XDECREF(h);
  if ( shapes && shapes != Py_None )
  { if ( PyDict_GET_SIZE(env_table) >= 256 )
      PyDict_Clear(env_table);
    if ( PyDict_SetItem(env_table, key, shapes) < 0 )
      Py_CLEAR(shapes);
  }
  Py_DECREF(key);
  return shapes;
}

/* The arguments at t0, ... as in_spec reads them, one character each, into argv
   (new references): 'p' a proper list of exactly 3 finite numbers (a tuple of 3
   floats), 'P' a list of exactly 3 such lists (a tuple of 3 such tuples), 'f' a
   finite number (a float), 'i' an integer within +-2^53 (an int), 'a' an atom
   (its handle, an int), 'e' an environment (env_of: the parsed objects), '-'
   skipped (nothing passed).  1 when all are of their form, 0 when one is not (or
   an environment cannot be serialised), -1 with a Python exception set. */
static int
read_args(term_t t0, const char *spec, PyObject **argv, int *argc)
{ term_t head = PL_new_term_ref();
  term_t tail = PL_new_term_ref();
  int n = 0, rc = 1;

  for(int a = 0; spec[a] && rc == 1; a++)
  { double v[9];
    PyObject *o = NULL;
    if ( n == ARGS_MAX )
    { PyErr_SetString(PyExc_ValueError, "eos_terms: in_spec too long");
      rc = -1;
      break;
    }
    switch(spec[a])
    { case 'p':
        if ( !get_float_list(t0+a, 3, v, head, tail) ||
             !isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2]) )
        { rc = 0;
          break;
        }
        o = float_tuple(v, 3);
        break;
      case 'P':
        if ( !get_float_rows(t0+a, 3, 3, v) )
        { rc = 0;
          break;
        }
        for(int k = 0; k < 9; k++)
        { if ( !isfinite(v[k]) )
            rc = 0;
        }
        if ( rc != 1 )
          break;
        o = PyTuple_New(3);
        for(int r = 0; o && r < 3; r++)
        { PyObject *row = float_tuple(&v[3*r], 3);
          if ( !row )
            Py_CLEAR(o);
          else
            PyTuple_SET_ITEM(o, r, row);
        }
        break;
      case 'f':
        if ( !PL_get_float(t0+a, v) || !isfinite(v[0]) )
        { rc = 0;
          break;
        }
        o = PyFloat_FromDouble(v[0]);
        break;
      case 'i':
      { int64_t i;
        if ( !PL_get_int64(t0+a, &i) || i > 9007199254740992LL || i < -9007199254740992LL )
        { rc = 0;
          break;
        }
        o = PyLong_FromLongLong((long long)i);
        break;
      }
      case 'a':
      { atom_t atom;
        if ( !PL_get_atom(t0+a, &atom) )
        { rc = 0;
          break;
        }
        o = PyLong_FromSize_t((size_t)atom);
        break;
      }
      case 'e':
        o = env_of(t0+a);
        if ( o == Py_None )
        { Py_DECREF(o);
          o = NULL;
          rc = 0;
        }
        break;
      case '-':
        continue;
      default:
        PyErr_SetString(PyExc_ValueError, "eos_terms: malformed in_spec");
        rc = -1;
        break;
    }
    if ( rc != 1 )
      break;
    if ( !o )
    { rc = -1;
      break;
    }
    argv[n++] = o;
  }
  if ( rc != 1 )
  { for(int k = 0; k < n; k++)
      Py_DECREF(argv[k]);
    n = 0;
  }
  *argc = n;
  return rc;
}

/* A spec of lists and floats only ("[ff[fff][fff][fff]]"), built from its end: the
   leaves in reverse, each consed onto the innermost open list, so that no list is
   counted first (put_item's skip_item) and one term handle serves each depth.  At
   t: TRUE, FALSE, or -1 with a Python exception set; the spec was checked when
   registered. */
#define LIST_DEPTH 8

static int
put_float_lists(term_t t, const char *spec, Py_ssize_t len, PyObject *const *items, Py_ssize_t n)
{ term_t open = PL_new_term_refs(LIST_DEPTH);
  term_t x = PL_new_term_ref();
  int depth = -1;
  Py_ssize_t next = n;

  for(Py_ssize_t k = len-1; k >= 0; k--)
  { switch(spec[k])
    { case ']':
        if ( ++depth == LIST_DEPTH )
        { PyErr_SetString(PyExc_ValueError, "eos_terms: out_spec too deep");
          return -1;
        }
        PL_put_nil(open+depth);
        break;
      case 'f':
      { double v;
        if ( next == 0 )
        { PyErr_SetString(PyExc_ValueError, "eos_terms: the result does not match out_spec");
          return -1;
        }
        if ( !double_of(items[--next], &v) )
          return -1;
        if ( !PL_put_float(x, v) || !PL_cons_list(open+depth, x, open+depth) )
          return FALSE;
        break;
      }
      case '[':
        if ( depth > 0 )
        { if ( !PL_cons_list(open+depth-1, open+depth, open+depth-1) )
            return FALSE;
        } else if ( !PL_put_term(t, open) )
          return FALSE;
        depth--;
        break;
    }
  }
  if ( next != 0 )
  { PyErr_SetString(PyExc_ValueError, "eos_terms: the result does not match out_spec");
    return -1;
  }
  return TRUE;
}

/* whether spec is lists of floats only (put_float_lists) */
static int
float_lists_only(const char *spec)
{ if ( *spec != '[' )
    return FALSE;
  for(; *spec; spec++)
  { if ( *spec != '[' && *spec != ']' && *spec != 'f' )
      return FALSE;
  }
  return TRUE;
}

/* unify the term at t with out_spec's term, its leaves the items of seq:
   TRUE, FALSE, or -1 with a Python exception set */
static int
unify_leaves(term_t t, PyObject *out_spec, PyObject *seq)
{ PyObject *fast = PySequence_Fast(seq, "a result must be a sequence of leaves");
  if ( !fast )
    return -1;
  leaves lv = { PySequence_Fast_ITEMS(fast), PySequence_Fast_GET_SIZE(fast), 0 };
  const char *spec = PyBytes_AS_STRING(out_spec);
  term_t built = PL_new_term_ref();
  int rc;
  if ( float_lists_only(spec) )
  { rc = put_float_lists(built, spec, PyBytes_GET_SIZE(out_spec), lv.items, lv.n);
    Py_DECREF(fast);
    return rc == TRUE ? (PL_unify(t, built) ? TRUE : FALSE) : rc;
  }
  rc = put_item(built, &spec, &lv);
  if ( rc == TRUE && (*spec != '\0' || lv.next != lv.n) )
  { PyErr_SetString(PyExc_ValueError, "eos_terms: the result does not match out_spec");
    rc = -1;
  }
  Py_DECREF(fast);
  if ( rc == TRUE )
    rc = PL_unify(t, built) ? TRUE : FALSE;
  return rc;
}

static foreign_t
dispatch(int i, term_t t0, int arity)
{ slot *s = &slots[i];
  PyGILState_STATE gil = PyGILState_Ensure();
  PyObject *answer = NULL;
  foreign_t rc = FALSE;

  if ( PyErr_CheckSignals() == 0 )
  { if ( interrupt_flag && PyList_Check(interrupt_flag) && PyList_GET_SIZE(interrupt_flag) > 0 )
      PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted");
    else if ( s->in_spec )
    { PyObject *argv[ARGS_MAX];
      int argc;
      int read = read_args(t0, PyBytes_AS_STRING(s->in_spec), argv, &argc);
      if ( read == 1 )
      { answer = PyObject_Vectorcall(s->body, argv, argc, NULL);
        for(int k = 0; k < argc; k++)
          Py_DECREF(argv[k]);
      } else if ( read == 0 )
        answer = Py_NewRef(Py_None);
      if ( answer && (PyTuple_Check(answer) || PyList_Check(answer)) )
      { int unified = unify_leaves(t0+arity-1, s->out_spec, answer);
        Py_DECREF(answer);
        answer = unified < 0 ? NULL : Py_NewRef(unified ? Py_True : Py_False);
      }
    } else
    { PyObject *t = PyLong_FromSize_t((size_t)t0);
      if ( t )
      { answer = PyObject_CallOneArg(s->body, t);
        Py_DECREF(t);
      }
    }
    if ( !PyErr_Occurred() )
    { if ( answer == Py_None && s->generic )
      { Py_DECREF(answer);
        answer = NULL;
        PyObject *handles = PyTuple_New(arity);
        if ( handles )
        { int ok = 1;
          for(int k = 0; k < arity && ok; k++)
          { PyObject *h = PyLong_FromSize_t((size_t)(t0+k));
            if ( h )
              PyTuple_SET_ITEM(handles, k, h);
            else
              ok = 0;
          }
          if ( ok )
            answer = PyObject_Call(s->generic, handles, NULL);
          Py_DECREF(handles);
        }
      }
      if ( answer )
      { int truth = PyObject_IsTrue(answer);
        Py_DECREF(answer);
        if ( truth >= 0 )
          rc = truth ? TRUE : FALSE;
      }
    } else
      Py_XDECREF(answer);
  }
  if ( PyErr_Occurred() )
  { PyObject *type, *value, *trace;
    PyErr_Fetch(&type, &value, &trace);
    PyErr_NormalizeException(&type, &value, &trace);
    if ( trace && value )
      PyException_SetTraceback(value, trace);
    PyObject *done = NULL;
    if ( raise_error && value )
    { PyObject *n = PyLong_FromLong(arity);
      if ( n )
      { done = PyObject_CallFunctionObjArgs(raise_error, s->name, n, value, NULL);
        Py_DECREF(n);
      }
    }
    if ( !done )
      PyErr_Clear();            /* the conversion of the error failed: the call fails */
    Py_XDECREF(done);
    Py_XDECREF(type);
    Py_XDECREF(value);
    Py_XDECREF(trace);
    rc = FALSE;
  }
  PyGILState_Release(gil);
  return rc;
}

#define SLOT(i) \
  static foreign_t slot_##i(term_t t0, int arity, void *context) \
  { (void)context; return dispatch(i, t0, arity); }
SLOT(0)  SLOT(1)  SLOT(2)  SLOT(3)  SLOT(4)  SLOT(5)  SLOT(6)  SLOT(7)
SLOT(8)  SLOT(9)  SLOT(10) SLOT(11) SLOT(12) SLOT(13) SLOT(14) SLOT(15)
SLOT(16) SLOT(17) SLOT(18) SLOT(19) SLOT(20) SLOT(21) SLOT(22) SLOT(23)
SLOT(24) SLOT(25) SLOT(26) SLOT(27) SLOT(28) SLOT(29) SLOT(30) SLOT(31)
typedef foreign_t (*slot_function)(term_t, int, void *);
static const slot_function slot_functions[SLOTS] =
{ slot_0,  slot_1,  slot_2,  slot_3,  slot_4,  slot_5,  slot_6,  slot_7,
  slot_8,  slot_9,  slot_10, slot_11, slot_12, slot_13, slot_14, slot_15,
  slot_16, slot_17, slot_18, slot_19, slot_20, slot_21, slot_22, slot_23,
  slot_24, slot_25, slot_26, slot_27, slot_28, slot_29, slot_30, slot_31
};

/* errors(raise_error, interrupt_flag): what an error becomes (see above) */
static PyObject *
eos_errors(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ if ( !check_nargs(nargs, 2, "errors") )
    return NULL;
  if ( !PyCallable_Check(args[0]) || !PyList_Check(args[1]) )
  { PyErr_SetString(PyExc_TypeError, "errors(callable, list)");
    return NULL;
  }
  Py_XSETREF(raise_error, Py_NewRef(args[0]));
  Py_XSETREF(interrupt_flag, Py_NewRef(args[1]));
  Py_RETURN_NONE;
}

/* environments(table, parse): where the 'e' arguments of in_spec are looked up
   (a dict: record_key bytes -> parsed objects, cleared at 256 entries) and what
   parses one on first sight (a callable of the term handle) */
static PyObject *
eos_environments(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ if ( !check_nargs(nargs, 2, "environments") )
    return NULL;
  if ( !PyDict_Check(args[0]) || !PyCallable_Check(args[1]) )
  { PyErr_SetString(PyExc_TypeError, "environments(dict, callable)");
    return NULL;
  }
  Py_XSETREF(env_table, Py_NewRef(args[0]));
  Py_XSETREF(env_parse, Py_NewRef(args[1]));
  Py_RETURN_NONE;
}

/* register(module, name, arity, body, generic[, in_spec, out_spec]): True, or
   False if Prolog refused.  Without the specs the predicate calls body(t0); with
   them, body(*arguments) as in_spec reads them (read_args), and a tuple or list
   it returns is unified, as the leaves of out_spec (unify_spec's notation), with
   the last argument; None still hands the call to generic, 0 fails. */
static PyObject *
eos_register(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{ if ( nargs != 5 && nargs != 7 )
  { PyErr_Format(PyExc_TypeError, "register() takes 5 or 7 arguments (%zd given)", nargs);
    return NULL;
  }
  PyObject *in_spec = nargs == 7 ? args[5] : NULL, *out_spec = nargs == 7 ? args[6] : NULL;
  if ( in_spec && (!PyBytes_Check(in_spec) || !PyBytes_Check(out_spec) ||
                   !skip_item(PyBytes_AS_STRING(out_spec)) ||
                   *skip_item(PyBytes_AS_STRING(out_spec)) != '\0' ||
                   PyBytes_GET_SIZE(in_spec) > ARGS_MAX) )
  { PyErr_SetString(PyExc_ValueError, "register: in_spec and out_spec must be specs (bytes)");
    return NULL;
  }
  PyObject *module = args[0], *name = args[1];
  long arity = PyLong_AsLong(args[2]);
  if ( arity == -1 && PyErr_Occurred() )
    return NULL;
  if ( !PyUnicode_Check(module) || !PyUnicode_Check(name) || arity < 0 || arity > 64 ||
       !PyCallable_Check(args[3]) || (args[4] != Py_None && !PyCallable_Check(args[4])) )
  { PyErr_SetString(PyExc_TypeError,
                    "register(module: str, name: str, arity: 0..64, body, generic or None)");
    return NULL;
  }
  const char *m = PyUnicode_AsUTF8(module), *n = PyUnicode_AsUTF8(name);
  if ( !m || !n )
    return NULL;
  int i;
  for(i = 0; i < slots_used; i++)
  { if ( slots[i].arity == arity &&
         PyUnicode_Compare(slots[i].module, module) == 0 &&
         PyUnicode_Compare(slots[i].name, name) == 0 )
      break;
  }
  if ( i == slots_used )
  { if ( slots_used == SLOTS )
    { PyErr_SetString(PyExc_RuntimeError, "register: no free slot");
      return NULL;
    }
    slots_used++;
    Py_XSETREF(slots[i].module, Py_NewRef(module));
    Py_XSETREF(slots[i].name, Py_NewRef(name));
    slots[i].arity = (int)arity;
  }
  Py_XSETREF(slots[i].body, Py_NewRef(args[3]));
  Py_XSETREF(slots[i].generic, args[4] == Py_None ? NULL : Py_NewRef(args[4]));
  Py_XSETREF(slots[i].in_spec, in_spec ? Py_NewRef(in_spec) : NULL);
  Py_XSETREF(slots[i].out_spec, out_spec ? Py_NewRef(out_spec) : NULL);
  if ( !PL_register_foreign_in_module(m, n, (int)arity, (pl_function_t)slot_functions[i],
                                      PL_FA_VARARGS) )
    Py_RETURN_FALSE;
  Py_RETURN_TRUE;
}

/* ------------------------------------------------------------------------------ */

static PyMethodDef methods[] =
{ {"init", (PyCFunction)(void(*)(void))eos_init, METH_FASTCALL,
   "init(atom_cache, atom_function): how a str becomes an atom handle"},
  {"get_floats", (PyCFunction)(void(*)(void))eos_get_floats, METH_FASTCALL,
   "get_floats(t0, n) -> tuple of n floats, or the 1-based position of a non-number"},
  {"get_args", (PyCFunction)(void(*)(void))eos_get_args, METH_FASTCALL,
   "get_args(t0, spec) -> tuple of finite floats, or None"},
  {"record_key", (PyCFunction)(void(*)(void))eos_record_key, METH_FASTCALL,
   "record_key(t) -> bytes (PL_record_external), or None"},
  {"unify_finger", (PyCFunction)(void(*)(void))eos_unify_finger, METH_FASTCALL,
   "unify_finger(t, joints, links, tip) -> 1 or 0"},
  {"unify_spec", (PyCFunction)(void(*)(void))eos_unify_spec, METH_FASTCALL,
   "unify_spec(t, spec, *items) -> 1 or 0"},
  {"errors", (PyCFunction)(void(*)(void))eos_errors, METH_FASTCALL,
   "errors(raise_error, interrupt_flag): how register()'s predicates raise"},
  {"environments", (PyCFunction)(void(*)(void))eos_environments, METH_FASTCALL,
   "environments(table, parse): how register()'s 'e' arguments are recognised"},
  {"register", (PyCFunction)(void(*)(void))eos_register, METH_FASTCALL,
   "register(module, name, arity, body, generic[, in_spec, out_spec]) -> True, or False"},
  {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module =
{ PyModuleDef_HEAD_INIT, "_eos_terms",
  "Term conversion for eos_bridge.lean and eos_bridge.rare (term conversion only).",
  -1, methods
};

PyMODINIT_FUNC
PyInit__eos_terms(void)
{ PyObject *m = PyModule_Create(&module);
  if ( m && PyModule_AddIntConstant(m, "VERSION", EOS_TERMS_VERSION) < 0 )
  { Py_DECREF(m);
    return NULL;
  }
  return m;
}
