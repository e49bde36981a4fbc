/* subdivided_sphere: a sphere made by recursively subdividing a tetrahedron,
   twice: on the left with flat shading and one normal per face, on the right
   with smooth shading and the vertex normals (the unit position). '+' and '-'
   change the subdivision depth, 'w' toggles a wire overlay. */
#include <math.h>
#include <GL/glut.h>

static int depth = 2, wire = 0, smooth = 0;

static void normalise(GLfloat *p)
{
    GLfloat d = (GLfloat)sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (d > 0.0f) {
        p[0] /= d;
        p[1] /= d;
        p[2] /= d;
    }
}

static void triangle(const GLfloat *a, const GLfloat *b, const GLfloat *c)
{
    if (!smooth) {
        /* the face normal: the cross product of two edges */
        GLfloat u[3], v[3], n[3];
        int i;
        for (i = 0; i < 3; ++i) {
            u[i] = b[i] - a[i];
            v[i] = c[i] - a[i];
        }
        n[0] = u[1] * v[2] - u[2] * v[1];
        n[1] = u[2] * v[0] - u[0] * v[2];
        n[2] = u[0] * v[1] - u[1] * v[0];
        normalise(n);
        glNormal3fv(n);
    }
    glBegin(wire ? GL_LINE_LOOP : GL_TRIANGLES);
    if (smooth) glNormal3fv(a);
    glVertex3fv(a);
    if (smooth) glNormal3fv(b);
    glVertex3fv(b);
    if (smooth) glNormal3fv(c);
    glVertex3fv(c);
    glEnd();
}

static void divide(const GLfloat *a, const GLfloat *b, const GLfloat *c, int n)
{
    GLfloat ab[3], bc[3], ca[3];
    int i;
    if (n <= 0) {
        triangle(a, b, c);
        return;
    }
    for (i = 0; i < 3; ++i) {
        ab[i] = a[i] + b[i];
        bc[i] = b[i] + c[i];
        ca[i] = c[i] + a[i];
    }
    normalise(ab);
    normalise(bc);
    normalise(ca);
    divide(a, ab, ca, n - 1);
    divide(b, bc, ab, n - 1);
    divide(c, ca, bc, n - 1);
    divide(ab, bc, ca, n - 1);
}

static void tetrahedron(int n)
{
    static const GLfloat v[4][3] = {
        {0.0f, 0.0f, 1.0f},
        {0.0f, 0.942809f, -0.333333f},
        {-0.816497f, -0.471405f, -0.333333f},
        {0.816497f, -0.471405f, -0.333333f}};
    divide(v[0], v[1], v[2], n);
    divide(v[3], v[2], v[1], n);
    divide(v[0], v[3], v[1], n);
    divide(v[0], v[2], v[3], n);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glTranslatef(-1.1f, 0.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    smooth = 0;
    glShadeModel(GL_FLAT);
    tetrahedron(depth);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.1f, 0.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    smooth = 1;
    glShadeModel(GL_SMOOTH);
    tetrahedron(depth);
    glPopMatrix();

    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= 2 * h)
        glOrtho(-2.2, 2.2, -2.2 * (GLfloat)h / (GLfloat)w, 2.2 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-1.1 * (GLfloat)w / (GLfloat)h, 1.1 * (GLfloat)w / (GLfloat)h, -1.1, 1.1, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case '+': if (depth < 5) ++depth; break;
    case '-': if (depth > 0) --depth; break;
    case 'w': wire = !wire; break;
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    GLfloat diffuse[] = {1.0f, 0.8f, 0.3f, 1.0f};
    GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position[] = {2.0f, 3.0f, 4.0f, 0.0f};

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(440, 220);
    glutCreateWindow("subdivided_sphere");

    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);

    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
