/* SPDX-License-Identifier: BSD-2-Clause */
/* One way to read the XML files drumsim meets (modelDescription.xml, SystemStructure.ssd). */
#ifndef DRUMSIM_XML_DOC_H
#define DRUMSIM_XML_DOC_H

#include <libxml/tree.h>
#include <stddef.h>

/* Parses xml[0..len) with libxml2: no network, nothing on the terminal, and no document type
 * declaration (so no entity expands). name is the file's name in messages, expected what it
 * should be ("a well-formed FMI 2.0 model description"), no_dtd_why why it has no DTD. Returns
 * the document (xmlFreeDoc it), or NULL with err saying what is wrong and where. */
xmlDocPtr ds_xml_read(const char *xml, size_t len, const char *name, const char *expected, const char *no_dtd_why,
                      char *err);

#endif
