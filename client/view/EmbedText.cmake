# Writes OUT, a C++ source defining `const char* const NAME` as the text of IN (the viewer's
# bundle), split into raw string literals of at most 16,000 characters each.
file(READ "${IN}" text)
string(LENGTH "${text}" length)
set(body "// Generated from ${IN} by client/view/EmbedText.cmake; do not edit.\nnamespace rmpd {\nextern const char* const ${NAME};\nconst char* const ${NAME} =\n")
set(offset 0)
while(offset LESS length)
  string(SUBSTRING "${text}" ${offset} 16000 chunk)
  string(APPEND body "R\"rmpd_embed(${chunk})rmpd_embed\"\n")
  math(EXPR offset "${offset} + 16000")
endwhile()
string(APPEND body ";\n}  // namespace rmpd\n")
file(WRITE "${OUT}" "${body}")
