"""``parse_protocol``: natural-language protocol text -> :class:`StructuredProtocol`, offline.

The rule parser reads the text sentence by sentence (:mod:`.segment`), decides for
each clause whether it is plate work or preparation (:mod:`.sentence_reader`), builds typed
steps with normalized quantities (:mod:`.steps`, :mod:`.quantities`), repairs what
the text says in several sentences or in an impossible order (:mod:`.reorder`) and
maps reagents to reservoirs (:mod:`.reservoirs`).  It never calls a model and never
invents a value: what it cannot read becomes a warning.
"""

from __future__ import annotations

from collections import Counter

from plateflow.errors import InputError, ParserDefect, PlateflowError
from plateflow.model.protocol import StructuredProtocol
from plateflow.parse.abbreviations import spell_out_acronyms
from plateflow.parse.amendments import apply_amendments
from plateflow.parse.api_calls import calls_as_words, comment_block_as_text
from plateflow.parse.arrow_maps import arrow_map_as_range
from plateflow.parse.asides import blank_leading_notes
from plateflow.parse.boxed_text import unframe_boxes
from plateflow.parse.bracket_remarks import blank_declared_remarks
from plateflow.parse.clean import clean_inline, vocabulary
from plateflow.parse.columns import split_columns
from plateflow.parse.config_steps import config_steps_as_sentences
from plateflow.parse.context import ParseContext
from plateflow.parse.continued_waits import continued_wait_temperatures
from plateflow.parse.contrasts import contrast_as_clauses
from plateflow.parse.corrections import apply_corrections
from plateflow.parse.delimited_tables import delimited_tables_as_pipes
from plateflow.parse.dissolving import dissolving_as_addition
from plateflow.parse.elided_units import elided_units_as_microlitres
from plateflow.parse.enclosed_numbers import enclosed_numbers_as_marks
from plateflow.parse.event_logs import event_logs_as_text
from plateflow.parse.faq_answers import faq_answers_with_verbs
from plateflow.parse.final_versions import drafts_before_final_list
from plateflow.parse.fronted_purposes import fronted_condition_last, fronted_purpose_last
from plateflow.parse.future_passive import present_passive
from plateflow.parse.gherkin import gherkin_as_text
from plateflow.parse.glossaries import apply_glossary, apply_named_definitions
from plateflow.parse.heading_scope import end_indented_preparation
from plateflow.parse.ini_methods import ini_methods_as_sentences
from plateflow.parse.json_exports import json_export_as_text
from plateflow.parse.labelled_lines import split_labelled_lines
from plateflow.parse.language import head_counts, read_markers, text_language, to_english
from plateflow.parse.latex_source import latex_as_text
from plateflow.parse.message_threads import blank_message_heads
from plateflow.parse.mojibake import repair_mojibake
from plateflow.parse.note_columns import note_columns_as_text
from plateflow.parse.noun_final_washes import noun_final_washes_verb_first
from plateflow.parse.ocr_confusions import repair_ocr_confusions
from plateflow.parse.org_mode import org_as_text
from plateflow.parse.outlines import outline_as_list
from plateflow.parse.page_furniture import blank_page_furniture
from plateflow.parse.parallel_translations import blank_parallel_translations
from plateflow.parse.per_well_moves import mark_per_well_moves, source_plate_starts
from plateflow.parse.plan_tables import plan_tables_as_items
from plateflow.parse.plates import plate_plan
from plateflow.parse.questions import answer_body, has_labelled_questions
from plateflow.parse.quoted_methods import quoted_methods_only
from plateflow.parse.read_wavelength import fill_read_wavelengths
from plateflow.parse.reader_chamber import reader_chamber_waits
from plateflow.parse.reduced_passive import reduced_passive_with_auxiliary
from plateflow.parse.reorder import finalize
from plateflow.parse.reservoirs import assign_reservoirs, moved_reservoirs
from plateflow.parse.restated_runs import drop_restated_table, summary_starts
from plateflow.parse.row_citations import apply_row_citations
from plateflow.parse.ruled_columns import split_ruled_columns
from plateflow.parse.run_order import apply_run_order
from plateflow.parse.runtime_parameters import with_parameter_defaults
from plateflow.parse.script_docstrings import docstrings_only
from plateflow.parse.segment import segment
from plateflow.parse.sentence_reader import SentenceReader
from plateflow.parse.slashed_verbs import join_slashed_verbs
from plateflow.parse.slide_titles import slide_titles_as_headings
from plateflow.parse.spoken_numbers import spoken_numbers_as_digits
from plateflow.parse.step_labels import cite_step_labels, step_labels
from plateflow.parse.step_titles import blank_step_titles
from plateflow.parse.step_volume_tables import apply_step_volume_tables
from plateflow.parse.struck import blank_struck
from plateflow.parse.summary_sections import summary_lines
from plateflow.parse.table_citations import merge_table_citations
from plateflow.parse.text_map import label_roles, text_plate_map
from plateflow.parse.thread_posts import blank_post_numbers
from plateflow.parse.time_stamps import blank_time_stamps, run_start_line, timers_into_steps
from plateflow.parse.topic_wells import topic_wells_last
from plateflow.parse.transposed_tables import transposed_tables_as_rows
from plateflow.parse.tube_strips import tube_strips_as_tubes
from plateflow.parse.unglue import unglue
from plateflow.parse.unread_language import unread_language
from plateflow.parse.value_maps import value_map_off
from plateflow.parse.volume_corrections import apply_volume_corrections
from plateflow.parse.weekdays import blank_weekday_labels
from plateflow.parse.wells import plate_grid
from plateflow.parse.word_order import move_fronted_inserts, take_then_transfer
from plateflow.parse.worksheet_tables import worksheet_tables_as_items

MAX_TEXT_CHARS = 1_000_000
"""Texts above this are refused: a protocol is a few kB (the CLI refuses 1 MB files too)."""


def refuse_unread_language(text: str, counts: Counter[str] | None = None) -> None:
    """InputError naming the language when the text is in one the rules do not read."""
    name, words = unread_language(text, read_markers(), counts=counts)
    if name:
        refuse_unread_language_named(name, words)


def refuse_unread_language_named(name: str, words: list[str]) -> None:
    """The one line that refuses a text in language ``name`` (``words``: what showed it)."""
    raise InputError(
        f"the text reads as {name} ({', '.join(words)}): the offline parser reads English, "
        "German, French, Spanish, Italian, Portuguese, Dutch, Swedish, Polish and Czech; "
        "translate the procedure into "
        "one of them, or parse it with a model (--parser, see 'plateflow translate --help')")


def parse_protocol(text: str) -> StructuredProtocol:
    """Parse a protocol text into a structured protocol, with no model at all.

    Warnings (a missing volume, a moved read, an unreadable plate sentence) are in
    ``protocol.warnings`` and in each step's ``warnings``; every step keeps the
    source ``span`` it came from.  Raises :class:`~plateflow.errors.InputError` for
    text that is empty, binary, too large, or contains no protocol step at all.
    """
    if not isinstance(text, str):
        raise InputError("the protocol must be text")
    if not text.strip():
        raise InputError("the protocol text is empty")
    if len(text) > MAX_TEXT_CHARS:
        raise InputError(
            f"the protocol text has {len(text):,} characters; the limit is {MAX_TEXT_CHARS:,} "
            "(pass the protocol section only)")
    if "\x00" in text[:8192]:
        raise InputError("the protocol text contains NUL bytes: it is binary, not text")
    text = json_export_as_text(text)  # an ELN's JSON export: its strings (and their HTML) as lines
    text = repair_mojibake(text)  # 'Âµl', 'Â°C': UTF-8 read through Windows-1252, undone
    text = repair_ocr_confusions(text)  # 'l00 µl', 'the p1ate': a scanned page's OCR swaps
    text = latex_as_text(text)  # '\\SI{20}{\\micro\\litre}': a LaTeX source as the text it prints
    text = blank_page_furniture(text)  # a PDF's "Page 3 of 4" and its contents' "Scope .... 1"
    text = apply_glossary(text)  # "WB x3" with "Glossary / WB xN  wash N times with ..."
    text = apply_named_definitions(text)  # "run W3X80" with "W3X80 = 3 cycles, 80 uL/well"
    text = org_as_text(text)  # "** TODO 1) 40 ul enzyme ...": an Org heading's state is no word
    text = gherkin_as_text(text)  # "When I dispense 180 uL ...": a feature file's steps
    text = slide_titles_as_headings(text)  # a pasted deck's "Slide 7 - Antigen + block"
    text = outline_as_list(text)  # an outline's tab-indented items: bullets under titles
    text = docstrings_only(text)  # a reader script's docstring holds the protocol, not its code
    text = event_logs_as_text(text)  # "08:56:10 | jdoe | RUN_START | Kinetic: ...": its events
    text = unframe_boxes(text)  # a poster's methods box: "| 75 µL std per well |", no table
    text = enclosed_numbers_as_marks(text)  # a quick card's "① 16 µL lysate": item "1."
    text = split_columns(text)  # two PDF columns merged line by line: one column, then the other
    text = plan_tables_as_items(text)  # "T4  Drug exposure  Tue 10:30  72 h  ███": a plan's task
    text = worksheet_tables_as_items(text)  # "S060 [x] EQP=INC-05; T=24h  Incubate 24 h": words
    text = note_columns_as_text(text)  # "Step | Note" rows: the instruction, not its remark
    text = split_ruled_columns(text)  # "D.1 ... | A.1 ...": two procedures side by side
    text = config_steps_as_sentences(text)  # "- dispense: {what: X, vol: 40}": its sentence
    # (before the delimited tables: a flow item "{op: wash, cycles: 4}" has commas too)
    text = ini_methods_as_sentences(text)  # "[Step1]" / "Action=Dispense" / "Volume=50"
    text = delimited_tables_as_pipes(text)  # 'step;action;volume': a spreadsheet's step table
    text = transposed_tables_as_rows(text)  # "| Step 1 | Step 2" over "What | ...": on its side
    text = unglue(text)  # a paste that lost its spaces: words first (spans point at this text)
    text = tube_strips_as_tubes(text)  # "in a PCR strip": a row of tubes, no plate strip
    text = spoken_numbers_as_digits(text)  # "a hundred microliters", "read at four-fifty"
    text = elided_units_as_microlitres(text)  # dictated: "wash twice with 100 of PBS"
    text = faq_answers_with_verbs(text)  # "How do I wash?" / "3 times with 300 µl": "Wash 3 ..."
    text = quoted_methods_only(text)  # a reply to reviewers: the methods it quotes, only
    text = drafts_before_final_list(text)  # a thread's drafts above "the agreed steps:"
    text = with_parameter_defaults(text)  # "columns 3 to 2 + num_sample_cols": at the default
    text = blank_post_numbers(text)  # "5/ Then 5 µL of standard": a thread's post, numbered
    text = blank_message_heads(text)  # "Dana 07:51   wash 4x 80ul": a chat message's head
    text = split_labelled_lines(text)  # "   rows A-D: 100 uL X" / "   rows E-H: 100 uL Y": two adds
    text = blank_leading_notes(text)  # "3. (Note: work fast) Add ...": the step is the instruction
    text = blank_step_titles(text)  # "**Add reagent** — pipette 100 µL ...": the instruction
    text = blank_declared_remarks(text)  # "[brackets] = deviation from the plan": remarks
    text = blank_struck(text)  # "~~add 100 µL TMB~~": crossed out, no step and no name
    text = apply_amendments(text)  # "50 ul(a)" + "(a) use 20 ul"; "Step 2: 4 washes, not 3"
    text = blank_parallel_translations(text)  # a bilingual insert: each step's translation
    run_start = run_start_line(text)  # "t=0 ...": a notebook's timed run starts on that line
    text = blank_time_stamps(text)  # "12:55 Goat anti-mouse IgG-HRP added": when, not what
    text = blank_weekday_labels(text)  # "Mon: I seeded ...": when, not what
    text = timers_into_steps(text)  # "Incubate at RT.   01:00:00": the step's own time
    text = calls_as_words(comment_block_as_text(text))  # a script's comments; its delay calls
    counts = head_counts(text)  # one count of the words serves both language tests
    refuse_unread_language(text, counts)
    segmented = segment(text, run_start)
    end_indented_preparation(segmented, text)  # "Buffers:" over indented lines, then "1. Load"
    vocab = vocabulary(text)
    labels = text_plate_map(text)  # "S1 S1 S1 U1 ..." under "1 2 3 ...": the text's plate map
    ctx = ParseContext(grid=plate_grid(text), words=vocab, map_labels=labels,
                       map_roles=label_roles(text, labels))
    cleaned: dict[str, str] = {}  # the reader cleans a sentence more than once; this text only
    labels_cited = step_labels([s.mark for s in segmented.sentences])  # "A1." ... "B7."
    lang = text_language(text, counts)
    answers = has_labelled_questions(text)  # "Q: ...?" / "A: Right, 10 µL each": the answer

    def clean(raw: str) -> str:
        text = cleaned.get(raw)
        if text is None:
            text = cleaned[raw] = dissolving_as_addition(arrow_map_as_range(take_then_transfer(
                present_passive(reduced_passive_with_auxiliary(move_fronted_inserts(
                    noun_final_washes_verb_first(topic_wells_last(join_slashed_verbs(
                        contrast_as_clauses(fronted_condition_last(fronted_purpose_last(
                            value_map_off(cite_step_labels(to_english(clean_inline(
                                answer_body(raw) if answers else raw, vocab), lang),
                                labels_cited))))))))))))))
        return text

    reader = SentenceReader(ctx, clean)
    # the first list item: prose paragraphs above a numbered procedure introduce it
    reader.first_list_block = next((s.block for s in segmented.sentences if s.kind == "list"),
                                   None)
    reader.summary_lines = summary_lines(segmented)
    reader.run_start = run_start
    retold = summary_starts(segmented.sentences)  # "Summary of the procedure": told again
    reader.plates = plate_plan([s for s in segmented.sentences if s.start not in retold])
    for sentence in segmented.sentences:
        try:
            reader.read(sentence)
        except (PlateflowError, RecursionError, MemoryError):
            raise
        except Exception as exc:  # a defect of the rules: one line that names the line
            raise ParserDefect.at(sentence.line, sentence.raw, exc) from exc
    reader.flush_scheme()  # a pipetting scheme that ends the text
    drop_restated_table(ctx, segmented.sentences)  # a quick-reference table of the same run
    merge_table_citations(ctx, text)  # 'Add 100 µL ... as in Table 2': the table's row again
    apply_step_volume_tables(ctx, text)  # "b   blocking buffer   200 µL": step b's volume
    apply_row_citations(ctx, text)  # "(Table 2, line A)" / "Line A - medium ... 80 ul"
    apply_run_order(ctx, segmented.sentences, text)  # "Run order = 1, 2, 4, 3": as stated
    drafts = finalize(ctx, text)
    apply_corrections(drafts, text)  # "the incubation is 45 min, not 30": the last word
    drafts = apply_volume_corrections(drafts, ctx.warnings, text)  # "CORRECTION: use 20 uL X ..."
    fill_read_wavelengths(drafts, text)
    continued_wait_temperatures(drafts)  # "incubated for a further 48 h": at the last one's
    reader_chamber_waits(drafts, text)  # "chamber 37 °C" set once: "into reader, wait 10 min"
    spell_out_acronyms(drafts, text)  # "Add 200 µL WR": the working reagent the text defines
    mark_per_well_moves(drafts)  # "to the same wells of the assay plate": well by well
    ctx.plate_start, moved_starts = source_plate_starts(drafts, ctx.plate_start)
    ctx.warnings.extend(moved_starts)  # (the cell plate's medium: not the assay plate's)
    instrument = [draft.step for draft in drafts]
    if not instrument and not ctx.manual:
        name, words = unread_language(text, read_markers(), min_hits=3, counts=counts)
        if name:  # a short text: too few words to refuse it up front, but nothing was read
            refuse_unread_language_named(name, words)
        raise InputError(
            "no protocol steps found: the text has no instruction such as 'Add 100 µL of X to "
            "each well', 'Wash 3 times' or 'Incubate 1 h at 37 °C'")
    reservoirs = assign_reservoirs(instrument, ctx.explicit_reservoirs)
    warnings = list(ctx.warnings) + moved_reservoirs(ctx.explicit_reservoirs, reservoirs)
    if not instrument:
        warnings.append("no plate steps found: every step reads as preparation (manual work)")
    return StructuredProtocol(
        kit_title=clean_inline(segmented.title) if segmented.title else "",
        manual=ctx.manual, instrument=instrument, reservoirs=reservoirs, warnings=warnings,
        plate_start=ctx.plate_start)
