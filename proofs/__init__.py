"""The proof obligations of vdsg's contract, discharged with Z3 by `vdsg check-spec`.

Start at PROPOSITIONS.md (what is proved, in words). registry.OBLIGATIONS lists the obligations,
one module each; discharge.discharge(obligation) proves one or returns its replayed counterexample.
Importing this package imports z3; nothing on the runtime's per-decision path does.
"""
