/*
** registry.h -- every component kind ehalab knows, one row each.
**
** A kind's record (eha_component_desc, param.h) lives in the kind's own
** file: its name, family, one-line doc, parameter table, struct size, check
** and operations.  The registry lists them; the Lua binding makes one
** constructor per row (eha.<family>.<kind>{...}), eha.describe and the
** Parameters screen read the same rows, and a system takes a kind's
** operations from its row.  Adding a kind is its file plus one row in
** registry.c (Hopsan's one creator line, Lua's luaL_Reg).
*/
#ifndef EHA_REGISTRY_H
#define EHA_REGISTRY_H

#include "model/param.h"

/* the largest component struct: what a slot of any kind needs */
#define EHA_KIND_MAX_SIZE 512

extern const eha_component_desc *const eha_registry[];
extern const int eha_registry_count;

/* the kind by name ("pump.gear"), or NULL */
const eha_component_desc *eha_kind_find(const char *name);
/* the kind by name if it belongs to family, else NULL */
const eha_component_desc *eha_kind_in_family(const char *name, const char *family);
/* the operations of kind k if it is of family, else NULL (no kind, or another family's) */
const void *eha_kind_ops(const eha_component_desc *k, const char *family);
/* the kinds of a family as "pump.map, pump.linear, ..." into buf; returns buf */
const char *eha_kind_list(const char *family, char *buf, size_t n);

#endif
