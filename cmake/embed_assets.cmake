# cmake -DROOT=<source dir> -DOUT=<file.c> -P embed_assets.cmake
# Writes the C table declared in server/src/http/http_assets.h with the bytes of
# openapi.yaml, schemas/*.json and the web page (web/*), so the daemon serves
# them without disk. Each file's ETag is the start of its SHA-256.
file(GLOB schemas RELATIVE "${ROOT}" "${ROOT}/schemas/*.json")
file(GLOB web RELATIVE "${ROOT}" "${ROOT}/web/*")
list(SORT schemas)
list(SORT web)
set(code "/* Generated from openapi.yaml, schemas/ and web/ by embed_assets.cmake. */\n#include \"http/http_assets.h\"\n\n")
set(table "")
string(REPEAT "." 32 line) # 16 bytes a line
set(i 0)
foreach(name IN ITEMS openapi.yaml ${schemas} ${web})
  file(READ "${ROOT}/${name}" hex HEX)
  file(SHA256 "${ROOT}/${name}" sum)
  string(SUBSTRING "${sum}" 0 20 tag)
  string(LENGTH "${hex}" len)
  math(EXPR len "${len} / 2")
  string(REGEX REPLACE "(${line})" "\\1\n" hex "${hex}")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND code "static const unsigned char asset${i}[] = {\n${bytes}0x00};\n")
  string(APPEND table "    {\"${name}\", asset${i}, ${len}, \"\\\"${tag}\\\"\"},\n")
  math(EXPR i "${i} + 1")
endforeach()
string(APPEND code "\nconst aerod_http_asset aerod_http_assets[] = {\n${table}};\n"
                   "const size_t aerod_http_asset_count = ${i};\n")
file(WRITE "${OUT}" "${code}")
