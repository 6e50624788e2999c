# expect: a second YAML document
# Found by the fuzzer (tools/fuzz.sh): a stray ',' before the first key. yaml-cpp 0.7 reads it as an
# endless run of empty documents, and the loader hung instead of refusing the file.
, dimension: 1
scene: stray_comma
