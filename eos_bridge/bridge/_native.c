/*  _native.c: the one way between SWI-Prolog and Python (the CPython extension module
    eos_bridge.bridge._native, built by setuptools: setup.py).

    Into Python: every foreign predicate is registered PL_FA_VARARGS to entry() below,
    with its row of the table (eos_bridge/bridge/_predicates.py, or register()): its
    argument spec, its result spec and its Python function.  entry() finds the row of
    the predicate Prolog called, reads the arguments as the argument spec says, calls
    the function with them and unifies what it returns with the outputs as the result
    spec says.  A Python exception (and a Ctrl-C flagged in _foreign._INTERRUPT)
    becomes the Prolog exception error(python_error(Name/Arity, Class, Message), _).

    Back from Python: call() runs a goal from Python (Engine.call), its arguments put
    and its answer read by the same conversion, put() and read_term().

    The specs, one character per argument or output:

      argument  i an integer (int)            result  t any value, by its type (put)
                f a number (float)                    f a number (float)
                F a proper list of numbers            i an integer
                  (list of floats)                    F a sequence of numbers (a list
                p a point: a list of exactly 3          of floats)
                  finite numbers (3-tuple)            a a str (an atom)
                P a list of exactly 3 points
                  (3-tuple of 3-tuples)
                a an atom (str)
                e an environment: the parsed objects, parsed once (environments())
                  and then recognised by the term's serialised form
                t any term (read_term)

    No geometry and no test of a value live here: what a call computes, and every check
    of its arguments beyond their form, is the Python function's.

    The PL_* symbols resolve when the module is imported, against the libswipl that
    pyswip loaded (eos_bridge/bridge/_foreign.py loads it RTLD_GLOBAL first).
*/

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <SWI-Prolog.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define SPEC_MAX 32             /* arguments, and outputs, of one predicate */
#define ENV_TABLE_MAX 256       /* environments kept before the table is emptied */

static PyObject *var_type;      /* _foreign.Var, Compound, PlString (init) */
static PyObject *compound_type;
static PyObject *plstring_type;
static PyObject *interrupt_flag; /* _foreign._INTERRUPT: a list, set when not empty */
static PyObject *env_parse;     /* environments(parse): objects -> parsed objects */
static PyObject *env_table;     /* serialised environment (bytes) -> parsed objects */
static PyObject *atoms;         /* str -> atom handle (int): the atoms made here */
static PyObject *atom_names;    /* atom handle (int) -> str: the same atoms */
static PyObject *s_name, *s_args, *s_tolist, *s_true, *s_false, *s_none;

/* ------------------------------------------------------------------------------ */
/* Atoms: those made here are registered (kept for the process) and cached both ways;
   another atom's name is read each time, since it may be garbage-collected. */

static int
atom_of(PyObject *s, atom_t *out)
{ PyObject *h = PyDict_GetItemWithError(atoms, s);
  if ( h )
  { *out = (atom_t)PyLong_AsSize_t(h);
    return 1;
  }
  if ( PyErr_Occurred() )
    return 0;
  Py_ssize_t len;
  const char *text = PyUnicode_AsUTF8AndSize(s, &len);
  if ( !text )
    return 0;
  atom_t a = PL_new_atom_mbchars(REP_UTF8, (size_t)len, text);
  PyObject *key = PyUnicode_FromStringAndSize(text, len);   /* a str, not a subclass */
  PyObject *handle = PyLong_FromSize_t((size_t)a);
  int ok = key && handle && PyDict_SetItem(atoms, key, handle) == 0 &&
           PyDict_SetItem(atom_names, handle, key) == 0;
  Py_XDECREF(key);
  Py_XDECREF(handle);
  *out = a;
  return ok;
}

static PyObject *
name_of(atom_t a)
{ PyObject *handle = PyLong_FromSize_t((size_t)a);
  if ( !handle )
    return NULL;
  PyObject *name = PyDict_GetItemWithError(atom_names, handle);
  Py_DECREF(handle);
  if ( name )
    return Py_NewRef(name);
  if ( PyErr_Occurred() )
    return NULL;
  size_t len;
  char *text;
  if ( !PL_atom_mbchars(a, &len, &text, REP_UTF8) )
  { PyErr_SetString(PyExc_TypeError, "cannot convert a Prolog atom without text (a blob)");
    return NULL;
  }
  return PyUnicode_DecodeUTF8(text, (Py_ssize_t)len, NULL);
}

/* ------------------------------------------------------------------------------ */
/* Prolog -> Python */

static PyObject *read_term(term_t t);

static PyObject *
read_list(term_t t)
{ PyObject *list = PyList_New(0);
  term_t head = PL_new_term_ref();
  term_t rest = PL_copy_term_ref(t);
  if ( !list )
    return NULL;
  while ( PL_get_list(rest, head, rest) )   /* a partial list: as far as it is bound */
  { PyObject *item = read_term(head);
    if ( !item || PyList_Append(list, item) < 0 )
    { Py_XDECREF(item);
      Py_DECREF(list);
      return NULL;
    }
    Py_DECREF(item);
  }
  return list;
}

static PyObject *
read_compound(term_t t)
{ atom_t name;
  size_t arity;
  if ( !PL_get_name_arity(t, &name, &arity) )
    return PyErr_Format(PyExc_TypeError, "cannot read a compound term");
  PyObject *args = PyTuple_New((Py_ssize_t)arity);
  term_t arg = PL_new_term_ref();
  if ( !args )
    return NULL;
  for(size_t i = 0; i < arity; i++)
  { PyObject *item;
    if ( !PL_get_arg(i+1, t, arg) || !(item = read_term(arg)) )
    { if ( !PyErr_Occurred() )
        PyErr_SetString(PyExc_TypeError, "cannot read a compound term");
      Py_DECREF(args);
      return NULL;
    }
    PyTuple_SET_ITEM(args, (Py_ssize_t)i, item);
  }
  PyObject *text = name_of(name);
  PyObject *out = text ? PyObject_CallFunctionObjArgs(compound_type, text, args, NULL) : NULL;
  Py_XDECREF(text);
  Py_DECREF(args);
  return out;
}

/* The Python image of the term at t: int, float, str (an atom), PlString, list,
   Compound, Var; a new reference, or NULL with an exception set. */
static PyObject *
read_term(term_t t)
{ switch( PL_term_type(t) )
  { case PL_VARIABLE:
      return PyObject_CallNoArgs(var_type);
    case PL_ATOM:
    { atom_t a;
      if ( !PL_get_atom(t, &a) )
        break;
      return name_of(a);
    }
    case PL_INTEGER:
    { int64_t v;
      if ( PL_get_int64(t, &v) )
        return PyLong_FromLongLong((long long)v);
      PyErr_SetString(PyExc_OverflowError, "a Prolog integer does not fit in 64 bits");
      return NULL;
    }
    case PL_RATIONAL:
    case PL_FLOAT:
    { double v;
      if ( !PL_get_float(t, &v) )
        break;
      return PyFloat_FromDouble(v);
    }
    case PL_STRING:
    { size_t len;
      char *text;
      if ( !PL_get_nchars(t, &len, &text, CVT_STRING|REP_UTF8|BUF_DISCARDABLE) )
        break;
      PyObject *s = PyUnicode_DecodeUTF8(text, (Py_ssize_t)len, NULL);
      PyObject *out = s ? PyObject_CallOneArg(plstring_type, s) : NULL;
      Py_XDECREF(s);
      return out;
    }
    case PL_NIL:
      return PyList_New(0);
    case PL_LIST_PAIR:
    case PL_TERM:
    { if ( Py_EnterRecursiveCall(" while reading a Prolog term") )
        return NULL;
      PyObject *out = PL_term_type(t) == PL_TERM ? read_compound(t) : read_list(t);
      Py_LeaveRecursiveCall();
      return out;
    }
    default:
      break;
  }
  return PyErr_Format(PyExc_TypeError, "cannot convert a Prolog term of type %d",
                      PL_term_type(t));
}

/* ------------------------------------------------------------------------------ */
/* Python -> Prolog: each put function returns 1, or 0 with a Python exception set */

static int
refused(void)
{ if ( !PyErr_Occurred() )
    PyErr_SetString(PyExc_MemoryError, "SWI-Prolog could not build the term (its stacks are full)");
  return 0;
}

static int
put_atom(term_t t, PyObject *s)
{ atom_t a;
  if ( !atom_of(s, &a) )
    return 0;
  return PL_put_atom(t, a) ? 1 : refused();
}

static int
put_int(term_t t, PyObject *o)          /* o: an int */
{ int overflow;
  long long v = PyLong_AsLongLongAndOverflow(o, &overflow);
  if ( overflow )
  { /* ctypes would have wrapped it silently (2**64 + 3 -> 3): refuse it */
    PyObject *text = PyObject_Str(o);
    if ( !text )
    { PyErr_Clear();
      text = PyUnicode_FromString("of more than 4300 digits");
    } else if ( PyUnicode_GET_LENGTH(text) > 40 )
    { Py_SETREF(text, PyUnicode_FromFormat("%.20U...(%zd digits)", text,
                                          PyUnicode_GET_LENGTH(text)));
    }
    if ( text )
    { PyErr_Format(PyExc_OverflowError, "the integer %U does not fit in 64 bits (a Prolog "
                   "integer on the bridge is an int64)", text);
      Py_DECREF(text);
    }
    return 0;
  }
  if ( v == -1 && PyErr_Occurred() )
    return 0;
  return PL_put_int64(t, (int64_t)v) ? 1 : refused();
}

static int put(term_t t, PyObject *o, PyObject **vars);

static int
put_list(term_t t, PyObject *seq, PyObject **vars)
{ PyObject *fast = PySequence_Fast(seq, "not a sequence");
  if ( !fast )
    return 0;
  Py_ssize_t n = PySequence_Fast_GET_SIZE(fast);
  PyObject **items = PySequence_Fast_ITEMS(fast);
  term_t head = PL_new_term_ref();
  int ok = PL_put_nil(t) ? 1 : refused();
  for(Py_ssize_t i = n-1; ok && i >= 0; i--)
  { PyObject *o = items[i];
    if ( Py_TYPE(o) == &PyFloat_Type )
      ok = PL_put_float(head, PyFloat_AS_DOUBLE(o)) ? 1 : refused();
    else
      ok = put(head, o, vars);
    if ( ok && !PL_cons_list(t, head, t) )
      ok = refused();
  }
  Py_DECREF(fast);
  return ok;
}

static int
put_compound(term_t t, PyObject *o, PyObject **vars)
{ PyObject *name = PyObject_GetAttr(o, s_name);
  PyObject *args = name ? PyObject_GetAttr(o, s_args) : NULL;
  PyObject *fast = args ? PySequence_Fast(args, "a Compound's args must be a tuple") : NULL;
  int ok = 0;
  atom_t a;
  if ( fast && !PyUnicode_Check(name) )
    PyErr_Format(PyExc_TypeError, "a Compound's name must be a str, got %R", name);
  else if ( fast && atom_of(name, &a) )
  { Py_ssize_t n = PySequence_Fast_GET_SIZE(fast);
    term_t a0 = PL_new_term_refs((int)n);
    ok = 1;
    for(Py_ssize_t i = 0; ok && i < n; i++)
      ok = put(a0+(term_t)i, PySequence_Fast_GET_ITEM(fast, i), vars);
    if ( ok && !PL_cons_functor_v(t, PL_new_functor(a, (size_t)n), a0) )
      ok = refused();
  }
  Py_XDECREF(fast);
  Py_XDECREF(args);
  Py_XDECREF(name);
  return ok;
}

/* a Var: the same variable wherever the same object occurs in one conversion */
static int
put_var(term_t t, PyObject *o, PyObject **vars)
{ if ( !*vars && !(*vars = PyDict_New()) )
    return 0;
  PyObject *known = PyDict_GetItemWithError(*vars, o);
  if ( known )
    return PL_put_term(t, (term_t)PyLong_AsSize_t(known)) ? 1 : refused();
  if ( PyErr_Occurred() || !PL_put_variable(t) )
    return refused();
  PyObject *handle = PyLong_FromSize_t((size_t)PL_copy_term_ref(t));
  int ok = handle && PyDict_SetItem(*vars, o, handle) == 0;
  Py_XDECREF(handle);
  return ok;
}

static int
put_text(term_t t, PyObject *s)         /* a PlString: a Prolog string */
{ Py_ssize_t len;
  const char *text = PyUnicode_AsUTF8AndSize(s, &len);
  if ( !text )
    return 0;
  return PL_put_chars(t, PL_STRING|REP_UTF8, (size_t)len, text) ? 1 : refused();
}

/* The Prolog image of o at t: bool the atom true/false, int (numpy's too) an integer
   (outside int64: OverflowError), other reals (numpy's too) a float, str an atom
   (PlString a string), list, tuple and numpy array a list, Compound a compound term,
   None the atom none, Var a variable; anything else TypeError. */
static int
put(term_t t, PyObject *o, PyObject **vars)
{ PyTypeObject *type = Py_TYPE(o);
  if ( type == &PyFloat_Type )          /* the common cases first, by exact type */
    return PL_put_float(t, PyFloat_AS_DOUBLE(o)) ? 1 : refused();
  if ( PyList_Check(o) || PyTuple_Check(o) )
  { if ( Py_EnterRecursiveCall(" while building a Prolog term") )
      return 0;
    int ok = put_list(t, o, vars);
    Py_LeaveRecursiveCall();
    return ok;
  }
  if ( type == &PyUnicode_Type )
    return put_atom(t, o);
  if ( type == &PyBool_Type )
    return put_atom(t, o == Py_True ? s_true : s_false);
  if ( type == &PyLong_Type )
    return put_int(t, o);
  if ( o == Py_None )
    return put_atom(t, s_none);
  if ( PyObject_TypeCheck(o, (PyTypeObject *)compound_type) )
  { if ( Py_EnterRecursiveCall(" while building a Prolog term") )
      return 0;
    int ok = put_compound(t, o, vars);
    Py_LeaveRecursiveCall();
    return ok;
  }
  if ( PyObject_TypeCheck(o, (PyTypeObject *)var_type) )
    return put_var(t, o, vars);
  if ( PyObject_TypeCheck(o, (PyTypeObject *)plstring_type) )
    return put_text(t, o);
  if ( PyUnicode_Check(o) )
    return put_atom(t, o);
  if ( PyLong_Check(o) )
    return put_int(t, o);
  if ( PyFloat_Check(o) )
    return PL_put_float(t, PyFloat_AS_DOUBLE(o)) ? 1 : refused();
  PyObject *tolist = PyObject_GetAttr(o, s_tolist);   /* numpy's arrays and scalars */
  if ( !tolist )
  { if ( !PyErr_ExceptionMatches(PyExc_AttributeError) )
      return 0;
    PyErr_Clear();
  } else
  { PyObject *plain = PyObject_CallNoArgs(tolist);
    Py_DECREF(tolist);
    if ( !plain )
      return 0;
    int ok;
    if ( Py_TYPE(plain) == type )
      ok = (PyErr_Format(PyExc_TypeError, "cannot convert %s to a Prolog term", type->tp_name), 0);
    else if ( Py_EnterRecursiveCall(" while building a Prolog term") )
      ok = 0;
    else
    { ok = put(t, plain, vars);
      Py_LeaveRecursiveCall();
    }
    Py_DECREF(plain);
    return ok;
  }
  if ( PyIndex_Check(o) )
  { PyObject *i = PyNumber_Index(o);
    int ok = i && put_int(t, i);
    Py_XDECREF(i);
    return ok;
  }
  if ( type->tp_as_number && type->tp_as_number->nb_float )
  { double v = PyFloat_AsDouble(o);
    if ( v == -1.0 && PyErr_Occurred() )
      return 0;
    return PL_put_float(t, v) ? 1 : refused();
  }
  PyErr_Format(PyExc_TypeError, "cannot convert %s to a Prolog term", type->tp_name);
  return 0;
}

/* ------------------------------------------------------------------------------ */
/* The arguments, by the argument spec */

/* TypeError "expected WHAT, got VALUE" naming the term at t; NULL */
static PyObject *
expected(term_t t, const char *what)
{ PyObject *value = read_term(t);
  if ( !value )
  { PyErr_Clear();
    value = PyUnicode_FromString("a term that does not convert");
  }
  if ( value )
  { PyErr_Format(PyExc_TypeError, "expected %s, got %R", what, value);
    Py_DECREF(value);
  }
  return NULL;
}

/* the proper list at t of exactly 3 finite numbers into v */
static int
get_point(term_t t, double *v, term_t head, term_t rest)
{ if ( !PL_put_term(rest, t) )
    return 0;
  for(int k = 0; k < 3; k++)
  { if ( !PL_get_list(rest, head, rest) || !PL_get_float(head, &v[k]) || !isfinite(v[k]) )
      return 0;
  }
  return PL_get_nil(rest);
}

static PyObject *
point_tuple(const double *v)
{ return Py_BuildValue("(ddd)", v[0], v[1], v[2]);
}

static PyObject *
read_floats(term_t t)
{ PyObject *list = PyList_New(0);
  term_t head = PL_new_term_ref();
  term_t rest = PL_copy_term_ref(t);
  Py_ssize_t k = 0;
  if ( !list )
    return NULL;
  while ( PL_get_list(rest, head, rest) )
  { double v;
    PyObject *f;
    k++;
    if ( !PL_get_float(head, &v) )
    { PyObject *value = read_term(head);
      if ( value )
      { PyErr_Format(PyExc_TypeError, "element %zd of a number list is %R", k, value);
        Py_DECREF(value);
      }
      Py_DECREF(list);
      return NULL;
    }
    if ( !(f = PyFloat_FromDouble(v)) || PyList_Append(list, f) < 0 )
    { Py_XDECREF(f);
      Py_DECREF(list);
      return NULL;
    }
    Py_DECREF(f);
  }
  if ( !PL_get_nil(rest) )
  { Py_DECREF(list);
    return expected(t, "a proper list of numbers");
  }
  return list;
}

static PyObject *
read_env(term_t t)
{ if ( !env_parse )
  { PyErr_SetString(PyExc_RuntimeError, "no parser of environments: environments() was not called");
    return NULL;
  }
  size_t len;
  char *record = PL_record_external(t, &len);
  if ( !record )
    return expected(t, "a list of objects");
  PyObject *key = PyBytes_FromStringAndSize(record, (Py_ssize_t)len);
  PL_erase_external(record);
  if ( !key )
    return NULL;
  PyObject *parsed = PyDict_GetItemWithError(env_table, key);
  if ( parsed || PyErr_Occurred() )
  { Py_DECREF(key);
    return Py_XNewRef(parsed);
  }
  PyObject *objects = read_term(t);
  parsed = objects ? PyObject_CallOneArg(env_parse, objects) : NULL;
  Py_XDECREF(objects);
  if ( parsed )
  { if ( PyDict_GET_SIZE(env_table) >= ENV_TABLE_MAX )
      PyDict_Clear(env_table);
    if ( PyDict_SetItem(env_table, key, parsed) < 0 )
      Py_CLEAR(parsed);
  }
  Py_DECREF(key);
  return parsed;
}

/* argument t read as kind says: a new reference, or NULL with an exception set */
static PyObject *
read_arg(char kind, term_t t)
{ switch(kind)
  { case 'f':
    { double v;
      if ( !PL_get_float(t, &v) )
        return expected(t, "a number");
      return PyFloat_FromDouble(v);
    }
    case 'i':
    { int64_t v;
      if ( !PL_get_int64(t, &v) )
        return expected(t, "an integer");
      return PyLong_FromLongLong((long long)v);
    }
    case 'p':
    { double v[3];
      term_t head = PL_new_term_ref(), rest = PL_new_term_ref();
      if ( !get_point(t, v, head, rest) )
        return expected(t, "a point [X, Y, Z] of finite numbers");
      return point_tuple(v);
    }
    case 'P':
    { double v[9];
      term_t row = PL_new_term_ref(), rest = PL_copy_term_ref(t);
      term_t head = PL_new_term_ref(), tail = PL_new_term_ref();
      for(int r = 0; r < 3; r++)
      { if ( !PL_get_list(rest, row, rest) || !get_point(row, &v[3*r], head, tail) )
          return expected(t, "three points [[X, Y, Z], ...] of finite numbers");
      }
      if ( !PL_get_nil(rest) )
        return expected(t, "three points [[X, Y, Z], ...] of finite numbers");
      return Py_BuildValue("((ddd)(ddd)(ddd))", v[0], v[1], v[2], v[3], v[4], v[5],
                           v[6], v[7], v[8]);
    }
    case 'F':
      return read_floats(t);
    case 'a':
    { atom_t a;
      if ( !PL_get_atom(t, &a) )
        return expected(t, "an atom");
      return name_of(a);
    }
    case 'e':
      return read_env(t);
    case 't':
      return read_term(t);
  }
  return PyErr_Format(PyExc_ValueError, "unknown argument kind %c", kind);
}

/* ------------------------------------------------------------------------------ */
/* The results, by the result spec */

static int
put_result(term_t t, char kind, PyObject *o, PyObject **vars)
{ switch(kind)
  { case 't':
      return put(t, o, vars);
    case 'f':
    { double v = PyFloat_AsDouble(o);
      if ( v == -1.0 && PyErr_Occurred() )
      { PyErr_Clear();
        PyErr_Format(PyExc_TypeError, "the result must be a number, got %R", o);
        return 0;
      }
      return PL_put_float(t, v) ? 1 : refused();
    }
    case 'i':
    { PyObject *i = PyNumber_Index(o);
      if ( !i )
      { PyErr_Clear();
        PyErr_Format(PyExc_TypeError, "the result must be an integer, got %R", o);
        return 0;
      }
      int ok = put_int(t, i);
      Py_DECREF(i);
      return ok;
    }
    case 'a':
      if ( !PyUnicode_Check(o) )
      { PyErr_Format(PyExc_TypeError, "the result must be an atom (a str), got %R", o);
        return 0;
      }
      return put_atom(t, o);
    case 'F':
    { PyObject *fast = PySequence_Fast(o, "");
      if ( !fast )
      { PyErr_Clear();
        PyErr_Format(PyExc_TypeError, "the result must be a list of numbers, got %R", o);
        return 0;
      }
      Py_ssize_t n = PySequence_Fast_GET_SIZE(fast);
      PyObject **items = PySequence_Fast_ITEMS(fast);
      term_t head = PL_new_term_ref();
      int ok = PL_put_nil(t) ? 1 : refused();
      for(Py_ssize_t i = n-1; ok && i >= 0; i--)
      { double v = PyFloat_AsDouble(items[i]);
        if ( v == -1.0 && PyErr_Occurred() )
        { PyErr_Clear();
          PyErr_Format(PyExc_TypeError, "the result must be a list of numbers, got %R", o);
          ok = 0;
        } else if ( !PL_put_float(head, v) || !PL_cons_list(t, head, t) )
          ok = refused();
      }
      Py_DECREF(fast);
      return ok;
    }
  }
  PyErr_Format(PyExc_ValueError, "unknown result kind %c", kind);
  return 0;
}

/* ------------------------------------------------------------------------------ */
/* The rows and the entry */

typedef struct
{ predicate_t predicate;
  PyObject *name;               /* str */
  PyObject *function;
  char args[SPEC_MAX+1];
  char results[SPEC_MAX+1];
  int n_in, n_out;
  int semidet;                  /* a None result (a false one without outputs) fails */
} row;

static row **rows = NULL;
static int n_rows = 0;

static row *
row_of(predicate_t p)
{ for(int i = 0; i < n_rows; i++)
  { if ( rows[i]->predicate == p )
      return rows[i];
  }
  return NULL;
}

/* the pending Python exception as error(python_error(Name/Arity, Class, Message), _) */
static void
raise_in_prolog(PyObject *name, int arity)
{ PyObject *type, *value, *trace;
  PyErr_Fetch(&type, &value, &trace);
  PyErr_NormalizeException(&type, &value, &trace);
  PyObject *cls = type ? PyObject_GetAttrString(type, "__name__") : NULL;
  PyObject *message = value ? PyObject_Str(value) : NULL;
  const char *n = PyUnicode_AsUTF8(name);
  const char *c = cls && PyUnicode_Check(cls) ? PyUnicode_AsUTF8(cls) : NULL;
  Py_ssize_t len = 0;
  const char *m = message ? PyUnicode_AsUTF8AndSize(message, &len) : NULL;
  term_t ex = PL_new_term_ref();
  if ( n && c && m &&
       PL_unify_term(ex, PL_FUNCTOR_CHARS, "error", 2,
                           PL_FUNCTOR_CHARS, "python_error", 3,
                             PL_FUNCTOR_CHARS, "/", 2, PL_UTF8_CHARS, n, PL_INT, arity,
                             PL_UTF8_CHARS, c,
                             PL_NUTF8_STRING, (size_t)len, m,
                           PL_VARIABLE) )
    PL_raise_exception(ex);
  PyErr_Clear();                /* the error did not convert: the call just fails */
  Py_XDECREF(cls);
  Py_XDECREF(message);
  Py_XDECREF(type);
  Py_XDECREF(value);
  Py_XDECREF(trace);
}

/* unify the outputs at t with the result: 1, 0 (fail), -1 (a Python exception) */
static int
unify_results(const row *r, term_t t, PyObject *result)
{ PyObject *vars = NULL;
  int rc = 1;
  if ( r->n_out == 0 )
  { int truth = r->semidet ? PyObject_IsTrue(result) : 1;
    return truth < 0 ? -1 : truth;
  }
  if ( r->semidet && result == Py_None )
    return 0;
  if ( r->n_out == 1 )
  { term_t v = PL_new_term_ref();
    rc = put_result(v, r->results[0], result, &vars) ? PL_unify(t, v) : -1;
  } else
  { PyObject *fast = PySequence_Fast(result, "");
    if ( !fast || PySequence_Fast_GET_SIZE(fast) != r->n_out )
    { PyErr_Clear();
      PyErr_Format(PyExc_ValueError, "returned %R for %d outputs", result, r->n_out);
      Py_XDECREF(fast);
      return -1;
    }
    term_t v = PL_new_term_ref();
    for(int k = 0; rc == 1 && k < r->n_out; k++)
    { if ( !put_result(v, r->results[k], PySequence_Fast_GET_ITEM(fast, k), &vars) )
        rc = -1;
      else if ( !PL_unify(t+(term_t)k, v) )
        rc = 0;
    }
    Py_DECREF(fast);
  }
  Py_XDECREF(vars);
  return rc;
}

static foreign_t
call_row(const row *r, term_t t0)
{ PyObject *argv[SPEC_MAX];
  int argc = 0, rc = -1;
  PyObject *function = Py_NewRef(r->function);
  PyObject *name = Py_NewRef(r->name);    /* the row may be replaced during the call */
  int arity = r->n_in + r->n_out;

  if ( PyErr_CheckSignals() == 0 )
  { if ( PyList_GET_SIZE(interrupt_flag) > 0 )   /* Ctrl-C during the query */
      PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted");
    else
    { for(; argc < r->n_in; argc++)
      { if ( !(argv[argc] = read_arg(r->args[argc], t0+(term_t)argc)) )
          break;
      }
      if ( argc == r->n_in )
      { PyObject *result = PyObject_Vectorcall(function, argv, (size_t)argc, NULL);
        if ( result )
        { rc = unify_results(r, t0+(term_t)r->n_in, result);
          Py_DECREF(result);
        }
      }
      for(int k = 0; k < argc; k++)
        Py_DECREF(argv[k]);
    }
  }
  if ( rc < 0 )
    raise_in_prolog(name, arity);
  Py_DECREF(function);
  Py_DECREF(name);
  return rc > 0 ? TRUE : FALSE;
}

/* every foreign predicate: the row of the predicate called, under the GIL */
static foreign_t
entry(term_t t0, int arity, control_t context)
{ predicate_t p = PL_foreign_context_predicate(context);
  PyGILState_STATE gil = PyGILState_Ensure();    /* the rows are read under the GIL */
  const row *r = row_of(p);
  foreign_t rc = r ? call_row(r, t0)
                   : (foreign_t)PL_warning("eos_bridge: a foreign predicate has no row");
  (void)arity;
  PyGILState_Release(gil);
  return rc;
}

static int
check_spec(PyObject *spec, const char *kinds, const char *what, char *out, int *n)
{ Py_ssize_t len;
  const char *s = PyUnicode_Check(spec) ? PyUnicode_AsUTF8AndSize(spec, &len) : NULL;
  if ( !s || len > SPEC_MAX || (Py_ssize_t)strspn(s, kinds) != len )
  { PyErr_Clear();
    PyErr_Format(PyExc_ValueError, "the %s spec must be a str of at most %d of \"%s\", got %R",
                 what, SPEC_MAX, kinds, spec);
    return 0;
  }
  memcpy(out, s, (size_t)len+1);
  *n = (int)len;
  return 1;
}

/* register(module, name, function, args, results, semidet): module:name/arity, arity
   the length of the two specs (str), a foreign predicate that calls function */
static PyObject *
nat_register(PyObject *self, PyObject *args)
{ const char *module, *name;
  PyObject *function, *in_spec, *out_spec;
  int semidet;
  row r = {0};
  if ( !PyArg_ParseTuple(args, "ssOUUp:register", &module, &name, &function, &in_spec,
                         &out_spec, &semidet) )
    return NULL;
  if ( !PyCallable_Check(function) )
    return PyErr_Format(PyExc_TypeError, "register: %R is not callable", function);
  if ( !check_spec(in_spec, "ifFpPaet", "argument", r.args, &r.n_in) ||
       !check_spec(out_spec, "tfiFa", "result", r.results, &r.n_out) )
    return NULL;
  int arity = r.n_in + r.n_out;
  predicate_t p = PL_predicate(name, arity, module);
  row *known = row_of(p);
  if ( !known )
  { row **more = PyMem_Realloc(rows, sizeof(row *) * (size_t)(n_rows+1));
    if ( !more )
      return PyErr_NoMemory();
    rows = more;
    if ( !(known = PyMem_Calloc(1, sizeof(row))) )
      return PyErr_NoMemory();
    if ( !PL_register_foreign_in_module(module, name, arity, (pl_function_t)entry,
                                        PL_FA_VARARGS) )
    { PyMem_Free(known);
      return PyErr_Format(PyExc_RuntimeError, "could not register foreign predicate %s:%s/%d",
                          module, name, arity);
    }
    known->predicate = p;
    rows[n_rows++] = known;
  }
  memcpy(known->args, r.args, sizeof(r.args));
  memcpy(known->results, r.results, sizeof(r.results));
  known->n_in = r.n_in;
  known->n_out = r.n_out;
  known->semidet = semidet;
  Py_XSETREF(known->name, PyUnicode_FromString(name));
  Py_XSETREF(known->function, Py_NewRef(function));
  if ( !known->name )
    return NULL;
  Py_RETURN_NONE;
}

/* ------------------------------------------------------------------------------ */
/* Python -> Prolog goals */

/* call(module, name, args): module:name(args...) once, its arguments put as put()
   does (one variable per Var object); the arguments as the goal left them (a tuple),
   or None if it failed or raised (PL_Q_CATCH_EXCEPTION). */
static PyObject *
nat_call(PyObject *self, PyObject *args)
{ const char *module, *name;
  PyObject *goal_args, *vars = NULL, *out = NULL;
  if ( !PyArg_ParseTuple(args, "ssO!:call", &module, &name, &PyTuple_Type, &goal_args) )
    return NULL;
  Py_ssize_t n = PyTuple_GET_SIZE(goal_args);
  fid_t frame = PL_open_foreign_frame();
  term_t t0 = PL_new_term_refs((int)n);
  int ok = 1, rc;
  for(Py_ssize_t i = 0; ok && i < n; i++)
    ok = put(t0+(term_t)i, PyTuple_GET_ITEM(goal_args, i), &vars);
  Py_XDECREF(vars);
  if ( ok )
  { predicate_t p = PL_predicate(name, (int)n, module);
    Py_BEGIN_ALLOW_THREADS      /* a foreign predicate takes the GIL back (entry) */
    rc = PL_call_predicate(NULL, PL_Q_NODEBUG|PL_Q_CATCH_EXCEPTION, p, t0);
    Py_END_ALLOW_THREADS
    if ( rc )
    { out = PyTuple_New(n);
      for(Py_ssize_t i = 0; out && i < n; i++)
      { PyObject *item = read_term(t0+(term_t)i);
        if ( item )
          PyTuple_SET_ITEM(out, i, item);
        else
          Py_CLEAR(out);
      }
    } else
      out = Py_NewRef(Py_None);
  }
  PL_discard_foreign_frame(frame);
  return out;
}

/* ------------------------------------------------------------------------------ */

/* init(Var, Compound, PlString, interrupt_flag) */
static PyObject *
nat_init(PyObject *self, PyObject *args)
{ PyObject *v, *c, *s, *flag;
  if ( !PyArg_ParseTuple(args, "O!O!O!O!:init", &PyType_Type, &v, &PyType_Type, &c,
                         &PyType_Type, &s, &PyList_Type, &flag) )
    return NULL;
  Py_XSETREF(var_type, Py_NewRef(v));
  Py_XSETREF(compound_type, Py_NewRef(c));
  Py_XSETREF(plstring_type, Py_NewRef(s));
  Py_XSETREF(interrupt_flag, Py_NewRef(flag));
  Py_RETURN_NONE;
}

/* environments(parse): what parses an environment's value on first sight ('e') */
static PyObject *
nat_environments(PyObject *self, PyObject *parse)
{ if ( !PyCallable_Check(parse) )
    return PyErr_Format(PyExc_TypeError, "environments: %R is not callable", parse);
  Py_XSETREF(env_parse, Py_NewRef(parse));
  PyDict_Clear(env_table);
  Py_RETURN_NONE;
}

static PyMethodDef methods[] =
{ {"init", nat_init, METH_VARARGS, "init(Var, Compound, PlString, interrupt_flag)"},
  {"environments", nat_environments, METH_O,
   "environments(parse): how an 'e' argument's value is parsed on first sight"},
  {"register", nat_register, METH_VARARGS,
   "register(module, name, function, args, results, semidet): a foreign predicate"},
  {"call", nat_call, METH_VARARGS,
   "call(module, name, args) -> the arguments as the goal left them, or None"},
  {NULL, NULL, 0, NULL}
};

static struct PyModuleDef module =
{ PyModuleDef_HEAD_INIT, "_native",
  "The foreign predicates' entry and the term conversion of eos_bridge.bridge.",
  -1, methods
};

PyMODINIT_FUNC
PyInit__native(void)
{ if ( !(atoms = PyDict_New()) || !(atom_names = PyDict_New()) || !(env_table = PyDict_New()) ||
       !(s_name = PyUnicode_InternFromString("name")) ||
       !(s_args = PyUnicode_InternFromString("args")) ||
       !(s_tolist = PyUnicode_InternFromString("tolist")) ||
       !(s_true = PyUnicode_InternFromString("true")) ||
       !(s_false = PyUnicode_InternFromString("false")) ||
       !(s_none = PyUnicode_InternFromString("none")) )
    return NULL;
  return PyModule_Create(&module);
}
