/*
 * Preloaded into pvpython, pvbatch and paraview by the ./mrnav launcher.
 *
 * Debian's expat (2.5.0-1+deb12u5) backports "reparse deferral", which the
 * VTK 9.2 XML parser bundled with ParaView 5.11 predates: files with raw
 * appended data (VTK's default, VMTK's and SimVascular's output) then fail
 * with "junk after document element". Newer VTK turns deferral off for each
 * parser; this shim does the same for every parser the process creates.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <expat.h>

typedef XML_Parser (*CreateFunction)(const XML_Char*);
typedef XML_Parser (*CreateNSFunction)(const XML_Char*, XML_Char);
typedef XML_Bool (*SetDeferralFunction)(XML_Parser, XML_Bool);

static XML_Parser DisableReparseDeferral(XML_Parser parser)
{
  /* Looked up at run time: an expat without the feature has nothing to fix. */
  static SetDeferralFunction setDeferral = 0;
  static int looked = 0;
  if (!looked) {
    setDeferral = (SetDeferralFunction)dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled");
    looked = 1;
  }
  if (parser && setDeferral) {
    setDeferral(parser, XML_FALSE);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  static CreateFunction create = 0;
  if (!create) {
    create = (CreateFunction)dlsym(RTLD_NEXT, "XML_ParserCreate");
  }
  return DisableReparseDeferral(create ? create(encoding) : 0);
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  static CreateNSFunction create = 0;
  if (!create) {
    create = (CreateNSFunction)dlsym(RTLD_NEXT, "XML_ParserCreateNS");
  }
  return DisableReparseDeferral(create ? create(encoding, separator) : 0);
}
