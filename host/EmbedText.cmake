# cmake -DIN=file -DOUT=file.inc -P EmbedText.cmake: IN as C++ string
# literals (raw, in pieces below the compilers' literal limits).
file(READ ${IN} text)
set(out "")
string(LENGTH "${text}" n)
set(pos 0)
while(pos LESS n)
  string(SUBSTRING "${text}" ${pos} 8000 piece)
  string(APPEND out "R\"vedo_embed(${piece})vedo_embed\"\n")
  math(EXPR pos "${pos} + 8000")
endwhile()
file(WRITE ${OUT} "${out}")
