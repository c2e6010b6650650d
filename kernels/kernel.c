/* kernel.c: element type table (node counts, Gauss counts, Abaqus names). */
#include <ctype.h>
#include "kernel.h"

static const struct { const char *name; int nnode, ngauss; } types[ELEM_NTYPES] = {
  {"M3D3", 3, 1}, {"M3D4", 4, 4}, {"M3D9", 9, 9}, {"T3D2", 2, 0}, {"MASS", 1, 0}};

int kernel_nnode(int type) { return type >= 0 && type < ELEM_NTYPES ? types[type].nnode : 0; }
int kernel_ngauss(int type) { return type >= 0 && type < ELEM_NTYPES ? types[type].ngauss : 0; }
const char *kernel_name(int type) { return type >= 0 && type < ELEM_NTYPES ? types[type].name : "?"; }

int kernel_type_from_name(const char *abaqus_name)
{
  if (!abaqus_name) return -1;
  for (int t = 0; t < ELEM_NTYPES; t++) {
    const char *a = abaqus_name, *b = types[t].name;
    while (*a && *b && toupper((unsigned char)*a) == *b) { a++; b++; }
    if (!*a && !*b) return t;
  }
  return -1;
}
