# Bad input: a file with nothing but comments.
# expect-key:
# expect-text: expected a mapping at the top level
