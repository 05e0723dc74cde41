# A protocol exported from an electronic lab notebook (or any tool) as one JSON document
# (parse/json_exports.py). Its strings are the protocol; its other values are the record.
# Keys are compared in lower case with "_" and "-" read as spaces.
# a string under one of these keys is a heading line over what follows it
heading_keys: [title, heading, header, section, section title, name, caption, label, step title]
# a value under one of these keys keeps the record (who, when, which file), never the protocol
record_keys: [id, uuid, entry id, eln, exported, export date, created, modified,
              updated, date, timestamp, time stamp, author, owner, user, users, signed,
              signed by, signature, witness, witnessed, tags, tag, keywords, version,
              revision, size, url, uri, href, link, path, file, filename, mime, mime type,
              checksum, hash, md5, sha1, sha256, status, project id, notebook id, type,
              format, schema, encoding, attachments, attachment, files, links]
# HTML elements that end a line of text (block elements); a list item becomes a list line
block_tags: [p, div, br, li, ul, ol, h1, h2, h3, h4, h5, h6, tr, table, section, pre,
             blockquote, hr, dt, dd, dl]
