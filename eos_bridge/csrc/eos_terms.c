/*  eos_terms.c: term conversion for the lean per-cycle bridge (eos_bridge/lean.py).

    It converts terms and nothing else: scalar arguments into a C array, and
    arrays of numbers into the result terms of foreign:finger_cycle/15.  No
    geometry and no control live here; the numbers come from eos_bridge/sim.py.
    `make setup` builds it when a C compiler is present; without it, lean.py
    does the same conversions through ctypes alone (tests/test_lean.py runs
    both paths).
*/

#include <SWI-Prolog.h>
#include <stdint.h>
#include <string.h>

/* Read the n arguments at t0, t0+1, ... as doubles (integers converted).
   Returns 0, or the 1-based position of the first argument that is not a number. */
int
eos_get_floats(term_t t0, int n, double *out)
{ for(int i = 0; i < n; i++)
  { if ( !PL_get_float(t0+i, &out[i]) )
      return i+1;
  }
  return 0;
}

static int
put_point(term_t point, term_t x, const double *v)
{ PL_put_nil(point);
  for(int k = 2; k >= 0; k--)
  { if ( !PL_put_float(x, v[k]) || !PL_cons_list(point, x, point) )
      return FALSE;
  }
  return TRUE;
}

/* [[Kind, [X, Y, Z]], ...] for n contacts: kinds[i] and xyz[3i..3i+2] */
static int
put_contacts(term_t list, const atom_t *kinds, const double *xyz, int n,
             term_t pair, term_t point, term_t x)
{ PL_put_nil(list);
  for(int i = n-1; i >= 0; i--)
  { if ( !put_point(point, x, &xyz[3*i]) )
      return FALSE;
    PL_put_nil(pair);
    if ( !PL_cons_list(pair, point, pair) ||
         !PL_put_atom(x, kinds[i]) ||
         !PL_cons_list(pair, x, pair) ||
         !PL_cons_list(list, pair, list) )
      return FALSE;
  }
  return TRUE;
}

/* Unify the five outputs of finger_cycle/15 at t (Joints, Link1, Link2,
   Link3, Tip): joints[12] the four joints; counts[3] the contacts of each
   link, whose kinds and points follow one another in kinds[] and xyz[]. */
int
eos_unify_finger(term_t t, const double *joints, const int *counts,
                 const atom_t *kinds, const double *xyz, int tip)
{ term_t list = PL_new_term_ref();
  term_t point = PL_new_term_ref();
  term_t pair = PL_new_term_ref();
  term_t x = PL_new_term_ref();

  PL_put_nil(list);
  for(int j = 3; j >= 0; j--)
  { if ( !put_point(point, x, &joints[3*j]) || !PL_cons_list(list, point, list) )
      return FALSE;
  }
  if ( !PL_unify(t, list) )
    return FALSE;
  int done = 0;
  for(int l = 0; l < 3; l++)
  { if ( !put_contacts(list, &kinds[done], &xyz[3*done], counts[l], pair, point, x) ||
         !PL_unify(t+1+l, list) )
      return FALSE;
    done += counts[l];
  }
  return PL_unify_int64(t+4, tip);
}

/* The rare calls (eos_bridge/rare.py).  Read the nargs arguments at t0, t0+1, ...,
   each a proper list of exactly n numbers, into out[nargs*n].  Returns 0, or the
   1-based position of the first argument that is not such a list. */
int
eos_get_float_lists(term_t t0, int nargs, int n, double *out)
{ term_t head = PL_new_term_ref();
  term_t tail = PL_new_term_ref();

  for(int a = 0; a < nargs; a++)
  { if ( !PL_put_term(tail, t0+a) )
      return a+1;
    for(int k = 0; k < n; k++)
    { if ( !PL_get_list(tail, head, tail) || !PL_get_float(head, &out[a*n+k]) )
        return a+1;
    }
    if ( !PL_get_nil(tail) )
      return a+1;
  }
  return 0;
}

/* The list at t of exactly rows lists of exactly n numbers into out[rows*n].
   Returns 0, or -1 if it is not such a list. */
int
eos_get_float_rows(term_t t, int rows, int n, double *out)
{ term_t row = PL_new_term_ref();
  term_t rest = PL_copy_term_ref(t);

  for(int r = 0; r < rows; r++)
  { if ( !PL_get_list(rest, row, rest) || eos_get_float_lists(row, 1, n, &out[r*n]) )
      return -1;
  }
  return PL_get_nil(rest) ? 0 : -1;
}

/* Read the arguments at t0, t0+1, ... as spec says, one character each: 'p' a
   list of exactly 3 numbers (3 doubles), 'P' a list of exactly 3 such lists (9
   doubles), 'f' a number (1 double), 'i' an integer within +-2^53 (1 double,
   exact), 'a' an atom (its handle, 1 double, exact: handles below 2^53 only), '-'
   skipped.  Returns 0, or the 1-based position of the first argument that is not
   of its form. */
int
eos_get_args(term_t t0, const char *spec, double *out)
{ int k = 0;
  for(int a = 0; spec[a]; a++)
  { switch(spec[a])
    { case 'p':
        if ( eos_get_float_lists(t0+a, 1, 3, &out[k]) )
          return a+1;
        k += 3;
        break;
      case 'P':
        if ( eos_get_float_rows(t0+a, 3, 3, &out[k]) )
          return a+1;
        k += 9;
        break;
      case 'f':
        if ( !PL_get_float(t0+a, &out[k++]) )
          return a+1;
        break;
      case 'a':
      { atom_t atom;
        if ( !PL_get_atom(t0+a, &atom) || atom > ((atom_t)1 << 53) )
          return a+1;
        out[k++] = (double)atom;
        break;
      }
      case 'i':
      { int64_t v;
        if ( !PL_get_int64(t0+a, &v) || v > 9007199254740992LL || v < -9007199254740992LL )
          return a+1;
        out[k++] = (double)v;
        break;
      }
      default:
        break;
    }
  }
  return 0;
}

/* The serialised form of the term at t (PL_record_external) copied into buf of
   size bytes.  Returns its length, or -1 if it does not fit or cannot be made. */
long
eos_record_key(term_t t, char *buf, long size)
{ size_t len;
  char *rec = PL_record_external(t, &len);
  long n = -1;

  if ( rec )
  { if ( (long)len <= size )
    { memcpy(buf, rec, len);
      n = (long)len;
    }
    PL_erase_external(rec);
  }
  return n;
}

/* Unify the term at t with the term that spec describes, its numbers taken in
   order from v[] and its atoms from atoms[] (the rare calls' results,
   eos_bridge/rare.py): 'f' a float, 'i' an integer (a double holding one), 'a'
   an atom, '[' items ']' a proper list of the items, 'c(' items ')' a compound
   whose name is the next atom and whose arguments are the items.  The term is
   built with PL_put_* and PL_cons_* (cheaper than unifying it piece by piece)
   and unified once.  Returns TRUE or FALSE as PL_unify does (FALSE also for a
   malformed spec or a term too deep). */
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

static int
put_item(term_t t, const char **s, const double **v, const atom_t **a)
{ switch(**s)
  { case 'f':
      (*s)++;
      return PL_put_float(t, *(*v)++);
    case 'i':
      (*s)++;
      return PL_put_int64(t, (int64_t)*(*v)++);
    case 'a':
      (*s)++;
      PL_put_atom(t, *(*a)++);
      return TRUE;
    case '[':
    case 'c':
    { int compound = (**s == 'c');
      char close = compound ? ')' : ']';
      const char *p = *s + (compound ? 2 : 1);
      int n = 0;
      if ( compound && (*s)[1] != '(' )
        return FALSE;
      while ( *p && *p != close )
      { p = skip_item(p);
        if ( !p )
          return FALSE;
        n++;
      }
      if ( !*p || n > SPEC_MAX_ITEMS )
        return FALSE;
      atom_t name = compound ? *(*a)++ : 0;
      term_t items = n ? PL_new_term_refs(n) : 0;
      *s += compound ? 2 : 1;
      for(int i = 0; i < n; i++)
      { if ( !put_item(items+i, s, v, a) )
          return FALSE;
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
      return FALSE;
  }
}

int
eos_unify_spec(term_t t, const char *spec, const double *v, const atom_t *atoms)
{ const char *s = spec;
  term_t built = PL_new_term_ref();
  if ( !put_item(built, &s, &v, &atoms) || *s != '\0' )
    return FALSE;
  return PL_unify(t, built);
}
