*KEYWORD
*TITLE
base deck
*
       1             0.0             0.0             0.0       0       0
       2             1.0             0.0             0.0       0       0
       3             1.0             1.0             0.0       0       0
       4             0.0             1.0             0.0       0       0
*ELEMENT_SHELL
       1       1       1       2       3       4
*PART
plate
         1         1         1
*SECTION_SHELL
         1         2       1.0         2
       0.1       0.1       0.1       0.1
*MAT_ELASTIC
         1   7.85e-9  210000.0       0.3
*DEFINE_CURVE
         1
       0.0       1.0
       1.0       1.0
*CONTROL_TERMINATION
    1.0e-5
*END
$ regress: the mutation campaign of issue 16: *NODE damaged into '*', so the nodes were skipped (nodes 0)
$ and every element named absent nodes; run segfaulted.
$ expect-check: 2
$ expect-run: 2
$ expect-stderr: node_keyword_damaged.k:10: error: *ELEMENT_SHELL 1 field N1: node 1 is not defined
