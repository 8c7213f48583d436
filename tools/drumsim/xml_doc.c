/* SPDX-License-Identifier: BSD-2-Clause */
#include "xml_doc.h"

#include "util.h"

#include <libxml/parser.h>
#include <stdio.h>
#include <string.h>

/* libxml2 reports through a global handler by default; the parser context keeps the message. */
static void quiet(void *ctx, const char *msg, ...)
{
    (void)ctx;
    (void)msg;
}

xmlDocPtr ds_xml_read(const char *xml, size_t len, const char *name, const char *expected, const char *no_dtd_why,
                      char *err)
{
    if (len > 2147483647u) {
        ds_fail(err, "%s is too large", name);
        return NULL;
    }
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt) {
        ds_fail(err, "libxml2 cannot create a parser context");
        return NULL;
    }
    xmlSetGenericErrorFunc(NULL, quiet);
    xmlDocPtr doc =
        xmlCtxtReadMemory(ctxt, xml, (int)len, name, NULL, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!doc || !ctxt->wellFormed) {
        xmlErrorPtr e = xmlCtxtGetLastError(ctxt);
        char msg[300] = "not well-formed XML";
        if (e && e->message) {
            snprintf(msg, sizeof msg, "%s", e->message);
            size_t n = strlen(msg);
            while (n && (msg[n - 1] == '\n' || msg[n - 1] == ' ')) msg[--n] = '\0';
        }
        ds_fail(err, "%s line %d: malformed XML: %s (expected %s)", name, e ? e->line : 0, msg, expected);
        if (doc) xmlFreeDoc(doc);
        xmlFreeParserCtxt(ctxt);
        return NULL;
    }
    xmlFreeParserCtxt(ctxt);
    xmlDtdPtr dtd = doc->intSubset ? doc->intSubset : doc->extSubset;
    if (dtd) {
        ds_fail(err, "%s has a document type declaration <!DOCTYPE %s ...>: expected none (%s)", name,
                dtd->name ? ds_clip((const char *)dtd->name, 40) : "", no_dtd_why);
        xmlFreeDoc(doc);
        return NULL;
    }
    return doc;
}
