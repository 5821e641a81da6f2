# make fuzz: clang's libFuzzer over scene parsing, texture loading and the
# mesh shape's OBJ reader,
# with AddressSanitizer and UBSan (included by the Makefile).
FZ = build/fuzz
FZFLAGS = -g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
.PRECIOUS: $(FZ)/obj/%.o
$(FZ)/obj/%.o: src/%.c | build/.deps-ok
	@mkdir -p $(@D)
	clang -std=c11 -Iinclude -Isrc -D_POSIX_C_SOURCE=200809L $(FZFLAGS) -MMD -MP -c $< -o $@
# the objects' headers (without them an object built before a struct
# changed kept its old layout: a stale rough.o read NaN stations)
-include $(wildcard $(FZ)/obj/*/*.d)
$(FZ)/peel_oiio.so: src/io/image_oiio.cpp | build/.deps-ok
	@mkdir -p $(@D)
	clang++ -std=c++17 -Iinclude -Isrc $(FZFLAGS) -fPIC -shared -o $@ $< $(OIIO_LIBS)
$(FZ)/%: tests/fuzz/%.c $(LIB_SRC:src/%.c=$(FZ)/obj/%.o) | $(FZ)/peel_oiio.so
	clang -std=c11 -Iinclude -Isrc -D_POSIX_C_SOURCE=200809L $(FZFLAGS) -c $< -o $@.o
	clang++ -g -O1 -fsanitize=fuzzer,address,undefined -o $@ $@.o $(filter %.o,$^) $(LIBS)
fuzz: $(FZ)/fuzz_scene $(FZ)/fuzz_texture $(FZ)/fuzz_obj $(B)/lathe
	@mkdir -p $(FZ)/corpus_scene $(FZ)/corpus_texture $(FZ)/corpus_obj
	@cp scenes/*.scene tests/scenes/*.scene $(FZ)/corpus_scene/
	@for f in tests/bad/*.scene; do [ -f "$$f" ] && cp "$$f" $(FZ)/corpus_scene/; done; true
	@for f in textures/*.png tests/bad/*.png tests/bad/*.webp tests/ref/*.png; do [ -f "$$f" ] && { printf '\000' | cat - "$$f" > $(FZ)/corpus_texture/$$(basename $$f); }; done; true
	@cp tests/scenes/*.obj tests/bad/*.obj $(FZ)/corpus_obj/
	@$(B)/lathe 8 4 $(FZ)/corpus_obj/lathe.obj
	@rm -f $(FZ)/crash-* $(FZ)/leak-* $(FZ)/oom-* $(FZ)/timeout-*
	@$(call fuzz_run,fuzz_scene,scene,4096)
	@$(call fuzz_run,fuzz_texture,texture,65536)
	@$(call fuzz_run,fuzz_obj,obj,65536)

# A run passes when libFuzzer ended normally ("Done N runs"), said no ERROR
# and no UBSan "runtime error" (UBSan prints no ERROR line)
# and left no crash, leak, out-of-memory or timeout input in $(FZ)/ (the
# plugin silences stderr while it reads, so a report can be lost; the
# saved input and the missing "Done" still tell). Reproduce a failure with
# `$(FZ)/fuzz_NAME FILE`.
define fuzz_run
LSAN_OPTIONS=suppressions=tests/lsan.supp:print_suppressions=0 $(FZ)/$(1) -artifact_prefix=$(FZ)/ \
  -max_total_time=$(FUZZ_SECONDS) -max_len=$(3) -timeout=10 -rss_limit_mb=2048 $(FZ)/corpus_$(2) > $(FZ)/$(2).log 2>&1; \
  rc=$$?; grep -E "^#[0-9]+[[:space:]]*(DONE|INITED)|ERROR|runtime error|SUMMARY|^Done" $(FZ)/$(2).log; \
  if [ $$rc -ne 0 ] || ! grep -q "^Done [0-9]* runs" $(FZ)/$(2).log || grep -qE "ERROR:|runtime error" $(FZ)/$(2).log || \
     ls $(FZ)/crash-* $(FZ)/leak-* $(FZ)/oom-* $(FZ)/timeout-* >/dev/null 2>&1; then \
    echo "fuzz: $(1) failed (exit $$rc); see $(FZ)/$(2).log and any input saved in $(FZ)/"; exit 1; fi
endef

