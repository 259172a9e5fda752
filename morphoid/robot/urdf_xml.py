"""The URDF's XML tree: one safe parser and the element helpers reading and validating share.

Parsing never resolves entities or touches the network (a URDF is untrusted input); comments and
processing instructions are skipped by the helpers, and namespaced tags match by local name.
"""

from __future__ import annotations

from collections.abc import Iterator

from lxml import etree


def parse_urdf(xml: str, path: str = "") -> etree._Element:
    """Parse URDF text once; callers share the tree and must not modify it."""
    # The declaration may name another encoding; the text is already decoded, so force UTF-8.
    parser = etree.XMLParser(encoding="utf-8", resolve_entities=False, no_network=True,
                             huge_tree=True)
    return etree.fromstring(xml.encode("utf-8"), parser, base_url=path or None)


def local_name(el) -> str:
    """The tag of ``el`` without its namespace; "" for comments and processing instructions."""
    return etree.QName(el).localname if isinstance(el.tag, str) else ""


def xml_children(el, tag: str) -> Iterator[etree._Element]:
    """The child elements of ``el`` whose local tag is ``tag``, in document order."""
    return (c for c in el if isinstance(c.tag, str) and local_name(c) == tag)


def xml_child(el, tag: str):
    """The first child element of ``el`` with local tag ``tag``, or None."""
    return next(xml_children(el, tag), None)
