# cmake -DINPUT=file -DOUTPUT=header -DNAME=SYMBOL -P embed_text.cmake
# Embeds a text file as a C++ raw string literal.
file(READ "${INPUT}" CONTENT)
file(WRITE "${OUTPUT}.tmp" "#pragma once\n// Generated from ${INPUT}; do not edit.\ninline constexpr const char* ${NAME} = R\"EMBEDDED(${CONTENT})EMBEDDED\";\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
