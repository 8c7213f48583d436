# SPDX-License-Identifier: BSD-2-Clause
# drumsim's parsers alone (no dlopen, no libzip): what the fuzz targets link. Included by
# tools/drumsim and by the libFuzzer project of tests/drumsim/fuzz, which compiles the same
# files again with its own instrumentation, so that the two lists cannot drift apart.
set(DRUMSIM_PARSER_FILES util.c diag.c numparse.c units.c model_description.c validate.c csv.c input_signal.c scene.c
    zip_cdir.c ssd.c xml_doc.c)
